#pragma once
// Finds widget texts that do not fit their widget: a label whose one line is wider than its
// contents (or whose wrapped lines are taller), a button narrower than its text needs, a group
// box title wider than its box, a tab bar tab squeezed below its text (elided) or out of the
// bar, an empty line edit's placeholder wider than the field, and the status bar's message
// running under its permanent fields. Each is described as
// "ClassName 'objectName': 'text' needs W px, has H px". repeatedTexts() finds a label that says
// its first part twice ("Idle — idle: select a target").

#include <QAbstractButton>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QStatusBar>
#include <QStringList>
#include <QStyle>
#include <QTabBar>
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

// The width a button's text needs. A push button's size hint has a floor of 80 px, which a
// short text ("x+") made narrower on purpose does not need: its text, icon and margins.
inline int buttonNeeds(const QAbstractButton* b) {
    const auto* push = qobject_cast<const QPushButton*>(b);
    if (!push) return b->minimumSizeHint().width();
    QString text = b->text();
    text.remove(QLatin1Char('&'));
    int needs = b->fontMetrics().horizontalAdvance(text);
    if (!b->icon().isNull()) needs += b->iconSize().width() + 4;
    const QStyle* style = b->style();
    needs += 2 * style->pixelMetric(QStyle::PM_ButtonMargin, nullptr, b) +
             2 * style->pixelMetric(QStyle::PM_DefaultFrameWidth, nullptr, b);
    return std::min(needs, b->minimumSizeHint().width());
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
        const int needs = buttonNeeds(b);
        if (needs > b->width()) found << describeOverflow(b, b->text(), needs, b->width());
    }
    for (const QLineEdit* e : root->findChildren<QLineEdit*>()) {
        // An empty field's hint ("or type a driver URI, e.g. …") is read as a label is.
        if (!e->isVisibleTo(root) || !e->text().isEmpty() || e->placeholderText().isEmpty())
            continue;
        const int has = e->contentsRect().width() - 8;  // the frame's and the text's margins
        const int needs = e->fontMetrics().horizontalAdvance(e->placeholderText());
        if (needs > has) found << describeOverflow(e, e->placeholderText(), needs, has);
    }
    for (const QGroupBox* g : root->findChildren<QGroupBox*>()) {
        if (!g->isVisibleTo(root) || g->title().isEmpty()) continue;
        QString title = g->title();
        title.remove(QLatin1Char('&'));
        // The title sits inside the frame, indented, after the check box of a checkable box.
        const int needs =
            g->fontMetrics().horizontalAdvance(title) + 16 + (g->isCheckable() ? 20 : 0);
        if (needs > g->width()) found << describeOverflow(g, title, needs, g->width());
    }
    for (const QTabBar* bar : root->findChildren<QTabBar*>()) {
        if (!bar->isVisibleTo(root)) continue;
        for (int i = 0; i < bar->count(); ++i) {
            if (!bar->isTabVisible(i) || bar->tabText(i).isEmpty()) continue;
            const QRect tab = bar->tabRect(i);
            const int needs = bar->fontMetrics().horizontalAdvance(bar->tabText(i)) + 12;
            // Narrower than its text: the style elides it. Beyond the bar: only scroll buttons
            // would reach it.
            if (needs > tab.width() || tab.right() > bar->width())
                found << describeOverflow(bar, bar->tabText(i), needs,
                                          std::min(tab.width(), bar->width() - tab.left()));
        }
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

// Labels whose first part (before " — ") is said again in what follows it.
inline QStringList repeatedTexts(const QWidget* root) {
    QStringList found;
    for (const QLabel* l : root->findChildren<QLabel*>()) {
        if (!l->isVisibleTo(root)) continue;
        const QString text = l->text();
        const int dash = text.indexOf(QStringLiteral(" — "));
        if (dash <= 0) continue;
        const QString head = text.left(dash).trimmed();
        if (text.mid(dash + 3).contains(head, Qt::CaseInsensitive))
            found << QStringLiteral("%1 '%2': '%3' says '%4' twice")
                         .arg(QString::fromLatin1(l->metaObject()->className()), l->objectName(),
                              text, head);
    }
    return found;
}

}  // namespace vgr::test
