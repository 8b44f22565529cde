#pragma once
// Acting on a modal dialog from a test: exec() blocks until it is closed, so the test schedules
// what to do before opening it. The probe ends with `guard`, so one that found no dialog cannot
// act on a later test's.

#include <QApplication>
#include <QObject>
#include <QTimer>

#include <functional>

namespace vgr::test {

template <typename Dialog>
void whenDialogOpens(QObject* guard, const std::function<void(Dialog&)>& act) {
    QTimer::singleShot(0, guard, [guard, act] {
        auto* dialog = qobject_cast<Dialog*>(QApplication::activeModalWidget());
        if (!dialog) {
            QTimer::singleShot(20, guard, [guard, act] { whenDialogOpens<Dialog>(guard, act); });
            return;
        }
        act(*dialog);
    });
}

}  // namespace vgr::test
