#pragma once
// The operator theme: a dark neutral palette with high-contrast text, so that the images and
// the red overlays stand out and the window can run all day in a dim cell.

class QApplication;

namespace vgr::ui {

void applyOperatorTheme(QApplication& app);

}  // namespace vgr::ui
