#include "ui/StopKeyFilter.h"

#include <QAbstractSpinBox>
#include <QKeyEvent>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QTextEdit>
#include <QWidget>

namespace vgr::ui {
namespace {

bool isTextInput(const QObject* o) {
    return qobject_cast<const QLineEdit*>(o) || qobject_cast<const QAbstractSpinBox*>(o) ||
           qobject_cast<const QTextEdit*>(o) || qobject_cast<const QPlainTextEdit*>(o);
}

}  // namespace

StopKeyFilter::StopKeyFilter(std::function<void()> stop, QObject* parent)
    : QObject(parent), stop_(std::move(stop)) {}

bool StopKeyFilter::isPropagationOfLast(QObject* watched, const QKeyEvent* event) const {
    // An ignored key event climbs to the parents as the same object; one press, one stop.
    if (event != lastEvent_ || event->timestamp() != lastTimestamp_ || !lastReceiver_) return false;
    for (QObject* o = lastReceiver_->parent(); o; o = o->parent())
        if (o == watched) return true;
    return false;
}

bool StopKeyFilter::eventFilter(QObject* watched, QEvent* event) {
    if (event->type() != QEvent::KeyPress || !watched->isWidgetType()) return false;
    auto* key = static_cast<QKeyEvent*>(event);
    const bool esc = key->key() == Qt::Key_Escape;
    const bool space = key->key() == Qt::Key_Space && key->modifiers() == Qt::NoModifier;
    if (!esc && !space) return false;
    if (space && isTextInput(watched)) return false;
    if (isPropagationOfLast(watched, key)) return space;
    lastEvent_ = key;
    lastTimestamp_ = key->timestamp();
    lastReceiver_ = watched;
    stop_();
    return space;
}

}  // namespace vgr::ui
