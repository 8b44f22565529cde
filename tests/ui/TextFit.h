#pragma once
// Finds widget texts that do not fit their widget: a label whose one line is wider than its
// contents (or whose wrapped lines are taller), a button narrower than its text needs, and the
// status bar's message running under its permanent fields. Each is described as
// "ClassName 'objectName': 'text' needs W px, has H px".

#include <QAbstractButton>
#include <QLabel>
#include <QStatusBar>
#include <QStringList>
#include <QTextDocument>
#include <QWidget>

#include <algorithm>

namespace vgr::test {

inline QString describeOverflow(const QWidget* w, const QString& text, int needs, int has) {
    return QStringLiteral("%1 '%2': '%3' needs %4 px, has %5 px")
        .arg(QString::fromLatin1(w->metaObject()->className()), w->objectName(), text)
        .arg(needs)
        .arg(has);
}

inline QStringList overflowingTexts(const QWidget* root) {
    QStringList found;
    for (const QLabel* l : root->findChildren<QLabel*>()) {
        if (!l->isVisibleTo(root) || l->text().isEmpty() || l->pixmap().isNull() == false) continue;
        QString text = l->text();
        if (Qt::mightBeRichText(text)) {
            QTextDocument doc;
            doc.setHtml(text);
            text = doc.toPlainText();
        }
        const QRect box = l->contentsRect();
        const int margin = 2 * l->margin() + 2 * l->indent() * (l->indent() > 0);
        if (l->wordWrap()) {
            const int needs = l->heightForWidth(l->width());
            if (needs > l->height()) found << describeOverflow(l, text, needs, l->height());
            continue;
        }
        int needs = 0;
        for (const QString& line : text.split('\n'))
            needs = std::max(needs, l->fontMetrics().horizontalAdvance(line));
        if (needs + margin > box.width()) found << describeOverflow(l, text, needs, box.width());
    }
    for (const QAbstractButton* b : root->findChildren<QAbstractButton*>()) {
        if (!b->isVisibleTo(root) || b->text().isEmpty()) continue;
        // A tool bar's extension menu holds what does not fit: its buttons are not cut.
        if (b->width() == 0) continue;
        const int needs = b->minimumSizeHint().width();
        if (needs > b->width()) found << describeOverflow(b, b->text(), needs, b->width());
    }
    for (const QStatusBar* bar : root->findChildren<QStatusBar*>()) {
        const QString message = bar->currentMessage();
        if (message.isEmpty() || !bar->isVisibleTo(root)) continue;
        int right = bar->width();
        for (const QWidget* child : bar->findChildren<QWidget*>(Qt::FindDirectChildrenOnly))
            if (child->isVisible() && child->x() > 0) right = std::min(right, child->x());
        const int has = right - 8;  // the message's left margin and the gap before the fields
        const int needs = bar->fontMetrics().horizontalAdvance(message);
        if (needs > has) found << describeOverflow(bar, message, needs, has);
    }
    return found;
}

}  // namespace vgr::test
