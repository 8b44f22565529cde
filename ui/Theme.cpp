#include "ui/Theme.h"

#include <QApplication>
#include <QPalette>
#include <QStyleFactory>

namespace vgr::ui {

void applyOperatorTheme(QApplication& app) {
    app.setStyle(QStyleFactory::create("Fusion"));
    QPalette p;
    const QColor window(45, 47, 50);
    const QColor base(32, 34, 37);
    const QColor text(225, 228, 232);
    const QColor disabledText(120, 124, 130);
    p.setColor(QPalette::Window, window);
    p.setColor(QPalette::WindowText, text);
    p.setColor(QPalette::Base, base);
    p.setColor(QPalette::AlternateBase, QColor(40, 42, 46));
    p.setColor(QPalette::ToolTipBase, QColor(250, 250, 220));
    p.setColor(QPalette::ToolTipText, QColor(20, 20, 20));
    p.setColor(QPalette::Text, text);
    p.setColor(QPalette::Button, QColor(58, 61, 66));
    p.setColor(QPalette::ButtonText, text);
    p.setColor(QPalette::BrightText, QColor(255, 80, 80));
    p.setColor(QPalette::Highlight, QColor(52, 120, 198));
    p.setColor(QPalette::HighlightedText, Qt::white);
    p.setColor(QPalette::Link, QColor(110, 170, 240));
    p.setColor(QPalette::PlaceholderText, disabledText);
    p.setColor(QPalette::Disabled, QPalette::Text, disabledText);
    p.setColor(QPalette::Disabled, QPalette::ButtonText, disabledText);
    p.setColor(QPalette::Disabled, QPalette::WindowText, disabledText);
    app.setPalette(p);
    app.setStyleSheet(
        "QToolTip { color: #141414; background: #fafadc; border: 1px solid #888; }"
        "QDockWidget::title { background: #3a3d42; padding: 4px; }"
        "QStatusBar QLabel { padding: 0 8px; }");
}

}  // namespace vgr::ui
