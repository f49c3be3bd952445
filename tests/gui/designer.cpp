#include "designer.h"

#include <QAbstractSpinBox>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QCompleter>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QFile>
#include <QFileDialog>
#include <QInputDialog>
#include <QLineEdit>
#include <QListView>
#include <QListWidget>
#include <QMenu>
#include <QMenuBar>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QStyleOptionComboBox>
#include <QTest>
#include <QToolBar>
#include <QToolButton>
#include <functional>

#include "descriptioneditor.h"
#include "editors/behavioreditor.h"
#include "guitest.h"

namespace somod::guitest {
namespace {

// Waits, letting the window work, until `done` holds; false after a few seconds.
bool waitFor(const std::function<bool()>& done)
{
    for (int tries = 0; tries < 500; ++tries) {
        if (done())
            return true;
        QTest::qWait(10);
    }
    return done();
}

bool fail(const QString& why)
{
    qWarning("%s", qPrintable(why));
    return false;
}

QString plainText(QString text)
{
    text = text.section('\t', 0, 0);
    return text.remove('&');
}

// A point inside a field where a click puts the cursor in its text (not on its arrows).
QPoint textPoint(QWidget* widget)
{
    return {std::min(12, widget->width() / 4), widget->height() / 2};
}

void clickInto(QWidget* widget)
{
    QTest::mouseClick(widget, Qt::LeftButton, Qt::NoModifier, textPoint(widget));
}

void selectAllAndType(QWidget* widget, const QString& text)
{
    QTest::keyClick(widget, Qt::Key_A, Qt::ControlModifier);
    if (text.isEmpty())
        QTest::keyClick(widget, Qt::Key_Delete);
    else
        QTest::keyClicks(widget, text);
}

QAction* actionNamed(QMenu* menu, const QString& text)
{
    for (auto* action : menu->actions())
        if (plainText(action->text()) == text || action->data().toString() == text)
            return action;
    return nullptr;
}

// Clicks the items of `path` in `menu`, which is open, and in the submenus they open.
bool clickThrough(QMenu* menu, QStringList path)
{
    while (!path.isEmpty()) {
        QAction* action = actionNamed(menu, path.takeFirst());
        if (!action || !action->isEnabled())
            return fail(QString("no enabled entry in the menu %1").arg(menu->objectName()));
        const QPoint at = menu->actionGeometry(action).center();
        QTest::mouseMove(menu, at);
        QTest::mouseClick(menu, Qt::LeftButton, Qt::NoModifier, at);
        if (QMenu* submenu = action->menu()) {
            if (!waitFor([submenu] { return submenu->isVisible(); }))
                return fail("the submenu " + submenu->objectName() + " did not open");
            menu = submenu;
        } else if (!path.isEmpty()) {
            return fail(action->text() + " opens no submenu");
        }
    }
    return true;
}

}  // namespace

// Without a window manager (Xvfb) nothing gives the window back the focus when a dialog or a
// popup closes: the designer clicks it first.
void Designer::activate() const
{
    QCoreApplication::processEvents();
    if (QApplication::activeWindow() == window_)
        return;
    window_->activateWindow();
    if (!QTest::qWaitForWindowActive(window_))
        qWarning("the main window cannot be made active");
}

bool clickMenuPath(QWidget* button, const QStringList& path)
{
    bool done = false;
    bool opened = false;
    // The menu runs its own event loop from the click: it is handled from a timer.
    std::function<void(int)> handle = [&](int triesLeft) {
        auto* menu = qobject_cast<QMenu*>(QApplication::activePopupWidget());
        if (!menu) {
            if (triesLeft > 0)
                QTimer::singleShot(10, [&handle, triesLeft] { handle(triesLeft - 1); });
            return;
        }
        opened = true;
        done = clickThrough(menu, path);
        if (!done)
            while (auto* popup = QApplication::activePopupWidget())
                popup->close();
    };
    QTimer::singleShot(10, [&handle] { handle(300); });
    QTest::mouseClick(button, Qt::LeftButton, Qt::NoModifier, button->rect().center());
    // The click returns when the menu closes; wait for the handler if the menu never came.
    if (!waitFor([&] { return opened; }))
        return fail(button->objectName() + " opened no menu");
    return done;
}

void DesignerTest::init()
{
    QVERIFY(folder_.isValid());
    window_ = std::make_unique<editor::MainWindow>(folder_.path() + "/recovery");
    window_->show();
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    designer_ = std::make_unique<Designer>(window_.get());
    designer_->closeDock("objectViewDock");
}

void DesignerTest::cleanup()
{
    designer_.reset();
    window_.reset();
}

void Designer::closeDock(const QString& name)
{
    if (auto* dock = window_->findChild<QDockWidget*>(name))
        dock->close();
}

bool Designer::showKind(FeatureKind kind)
{
    activate();
    auto* kinds = window_->kindList();
    const auto* item = kinds->item(static_cast<int>(kind) + 1);
    QTest::mouseClick(kinds->viewport(), Qt::LeftButton, Qt::NoModifier, kinds->visualItemRect(item).center());
    return window_->currentKind() == kind && !window_->showingDescription() ? true : fail("the type list did not change");
}

bool Designer::showDescription()
{
    activate();
    auto* kinds = window_->kindList();
    QTest::mouseClick(kinds->viewport(), Qt::LeftButton, Qt::NoModifier, kinds->visualItemRect(kinds->item(0)).center());
    return window_->showingDescription() ? true : fail("the description is not shown");
}

bool Designer::clickRow(QAbstractItemView* view, int row, Qt::KeyboardModifiers modifiers)
{
    const auto index = view->model()->index(row, 0);
    activate();
    if (!index.isValid())
        return fail(QString("%1 has no row %2").arg(view->objectName()).arg(row));
    view->scrollTo(index);
    QTest::mouseClick(view->viewport(), Qt::LeftButton, modifiers, view->visualRect(index).center());
    return view->currentIndex().row() == row ? true : fail(QString("row %1 of %2 is not current").arg(row).arg(view->objectName()));
}

bool Designer::selectFeature(FeatureKind kind, int row)
{
    if (!showKind(kind) || !clickRow(window_->featureList(kind), row))
        return false;
    return window_->currentIndex() == row ? true : fail("the feature is not selected");
}

// The button under the feature list (the toolbar has some of the same actions).
bool Designer::clickListButton(QAction* action)
{
    activate();
    for (auto* button : window_->findChildren<QToolButton*>())
        if (button->defaultAction() == action && !qobject_cast<QToolBar*>(button->parentWidget())) {
            if (!button->isEnabled())
                return fail(action->text() + " is disabled");
            QTest::mouseClick(button, Qt::LeftButton);
            return true;
        }
    return fail("no button for " + action->text());
}

bool Designer::add(FeatureKind kind, const QString& name)
{
    if (!showKind(kind))
        return false;
    const int before = window_->featureList(kind)->model()->rowCount();
    if (!clickListButton(window_->addAction()))
        return false;
    if (window_->featureList(kind)->model()->rowCount() != before + 1)
        return fail("Add added nothing");
    return rename(name);
}

bool Designer::rename(const QString& name)
{
    bool typed = false;
    whenDialogOpens([&](QWidget* dialog) {
        auto* input = qobject_cast<QInputDialog*>(dialog);
        auto* edit = input ? input->findChild<QLineEdit*>() : nullptr;
        auto* buttons = input ? input->findChild<QDialogButtonBox*>() : nullptr;
        if (!edit || !buttons) {
            dialog->close();
            return;
        }
        selectAllAndType(edit, name);
        QTest::mouseClick(buttons->button(QDialogButtonBox::Ok), Qt::LeftButton);
        typed = true;
    });
    const int renamed = window_->currentIndex();
    if (!clickListButton(window_->renameAction()))
        return false;
    if (!waitFor([&] { return typed; }))
        return fail("no rename dialog");
    // The renamed feature stays selected, so that Duplicate, Delete... act on it.
    return window_->currentIndex() == renamed ? true : fail("the renamed feature is no longer selected");
}

bool Designer::duplicate()
{
    return clickListButton(window_->duplicateAction());
}

bool Designer::remove()
{
    return clickListButton(window_->deleteAction());
}

bool Designer::moveUp()
{
    return clickListButton(window_->moveUpAction());
}

bool Designer::moveDown()
{
    return clickListButton(window_->moveDownAction());
}

bool Designer::saveAs(const QString& path)
{
    activate();
    bool typed = false;
    whenDialogOpens([&](QWidget* dialog) {
        auto* files = qobject_cast<QFileDialog*>(dialog);
        auto* name = files ? files->findChild<QLineEdit*>("fileNameEdit") : nullptr;
        if (!name) {
            qWarning("not a file dialog: %s", dialog->metaObject()->className());
            dialog->close();
            return;
        }
        auto* buttons = files->findChild<QDialogButtonBox*>("buttonBox");
        QAbstractButton* save = buttons ? buttons->button(QDialogButtonBox::Save) : nullptr;
        if (!save) {
            qWarning("no Save button in the file dialog");
            dialog->close();
            return;
        }
        QTest::keyClicks(name, path);
        // The name field completes paths: its popup would take a Return.
        if (auto* completion = name->completer(); completion && completion->popup()->isVisible())
            completion->popup()->hide();
        // While the dialog has not read the folder typed, its button opens it: once it has,
        // the button saves.
        for (int click = 0; click < 3 && files->isVisible(); ++click) {
            QTest::mouseClick(save, Qt::LeftButton);
            waitFor([files, save] { return !files->isVisible() || plainText(save->text()) == "Save"; });
        }
        typed = true;
    }, 1000);  // the file dialog takes its time
    if (!chooseFromMenuBar({"File", "Save As..."}))
        return false;
    if (!waitFor([&] { return typed; }))
        return fail("Save As... opened no file dialog");
    return QFile::exists(path) ? true : fail(path + " was not written");
}

QAction* Designer::windowAction(const QKeySequence& shortcut) const
{
    for (auto* action : window_->findChildren<QAction*>())
        if (action->shortcut() == shortcut)
            return action;
    return nullptr;
}

bool Designer::clickToolBar(const QKeySequence& shortcut)
{
    activate();
    auto* toolbar = window_->findChild<QToolBar*>("mainToolBar");
    auto* action = windowAction(shortcut);
    auto* button = toolbar && action ? toolbar->widgetForAction(action) : nullptr;
    if (!button || !button->isEnabled())
        return false;
    QTest::mouseClick(button, Qt::LeftButton);
    return true;
}

bool Designer::undo()
{
    return clickToolBar(QKeySequence::Undo);
}

bool Designer::redo()
{
    return clickToolBar(QKeySequence::Redo);
}

QWidget* Designer::editor() const
{
    if (window_->showingDescription())
        return window_->descriptionEditor();
    return window_->editor(window_->currentKind());
}

QWidget* Designer::findField(const QString& name) const
{
    activate();  // and it does what it had to first (showing the widgets of a rebuilt form)
    QWidget* root = editor();
    QWidget* found = nullptr;
    for (auto* widget : root->findChildren<QWidget*>(name))
        if (widget->isVisibleTo(root)) {  // a form being rebuilt hides the old widgets
            found = widget;
            break;
        }
    if (!found)
        qWarning("no visible field %s in the editor", qPrintable(name));
    return found;
}

bool Designer::type(const QString& name, const QString& text)
{
    QWidget* widget = findField(name);
    if (!widget)
        return false;
    if (auto* combo = qobject_cast<QComboBox*>(widget)) {
        if (!combo->lineEdit())
            return fail(name + " is not editable");
        widget = combo->lineEdit();
    }
    clickInto(widget);
    selectAllAndType(widget, text);
    return true;
}

bool Designer::choose(const QString& name, const QString& item)
{
    auto* combo = qobject_cast<QComboBox*>(findField(name));
    if (!combo)
        return fail(name + " is not a combo box");
    const int row = combo->findText(item, Qt::MatchExactly | Qt::MatchCaseSensitive);
    if (row < 0)
        return fail(QString("%1 does not offer %2").arg(name, item));
    QStyleOptionComboBox option;
    option.initFrom(combo);
    option.editable = combo->isEditable();
    option.subControls = QStyle::SC_All;
    const QRect arrow = combo->style()->subControlRect(QStyle::CC_ComboBox, &option, QStyle::SC_ComboBoxArrow, combo);
    QTest::mouseClick(combo, Qt::LeftButton, Qt::NoModifier, combo->isEditable() ? arrow.center() : combo->rect().center());
    auto* view = combo->view();
    if (!waitFor([view] { return view->isVisible(); }))
        return fail(name + " did not open its list");
    // The list ignores a release that comes right after it opened (a press-drag-release).
    QTest::qWait(QApplication::doubleClickInterval() + 50);
    const auto index = view->model()->index(row, combo->modelColumn());
    view->scrollTo(index);
    const QPoint at = view->visualRect(index).center();
    // The list highlights the entry under the mouse, and takes the highlighted one on release;
    // as a user does, click once it is highlighted (the editor may set the combo box again
    // while its list is open, when a deferred validation refreshes it).
    if (!waitFor([view, index, at] {
            QTest::mouseMove(view->viewport(), at);
            return view->currentIndex() == index;
        }))
        return fail(QString("%1 does not highlight %2 under the mouse").arg(name, item));
    QTest::mouseClick(view->viewport(), Qt::LeftButton, Qt::NoModifier, at);
    if (!waitFor([view] { return !view->isVisible(); }))
        return fail(name + " kept its list open");
    return combo->currentText() == item ? true : fail(QString("%1 shows %2, not %3").arg(name, combo->currentText(), item));
}

bool Designer::complete(const QString& name, const QString& typed, const QString& item)
{
    QWidget* widget = findField(name);
    if (auto* combo = qobject_cast<QComboBox*>(widget))
        widget = combo->lineEdit();
    auto* edit = qobject_cast<QLineEdit*>(widget);
    if (!edit || !edit->completer())
        return fail(name + " has no completion");
    clickInto(edit);
    selectAllAndType(edit, typed);
    auto* popup = edit->completer()->popup();
    if (!waitFor([popup] { return popup->isVisible(); }))
        return fail("no completion popup for " + typed);
    // Down to the entry, then Return, as the popup takes no synthetic clicks (it is not under
    // the mouse).
    const auto* model = popup->model();
    for (int row = 0; row < model->rowCount(); ++row) {
        QTest::keyClick(popup, Qt::Key_Down);
        if (popup->currentIndex().data().toString() != item)
            continue;
        QTest::keyClick(popup, Qt::Key_Return);
        return waitFor([popup] { return !popup->isVisible(); }) ? true : fail("the completion popup stays");
    }
    return fail(QString("the completion of %1 does not offer %2").arg(typed, item));
}

bool Designer::click(const QString& name)
{
    auto* widget = findField(name);
    if (!widget || !widget->isEnabled())
        return fail(name + " cannot be clicked");
    QTest::mouseClick(widget, Qt::LeftButton, Qt::NoModifier, widget->rect().center());
    return true;
}

bool Designer::setChecked(const QString& name, bool checked)
{
    auto* box = field<QCheckBox>(name);
    if (!box)
        return false;
    if (box->isChecked() != checked)
        QTest::mouseClick(box, Qt::LeftButton, Qt::NoModifier, QPoint(6, box->height() / 2));
    return box->isChecked() == checked ? true : fail(name + " did not toggle");
}

bool Designer::chooseFromMenu(const QString& button, const QStringList& path)
{
    auto* widget = findField(button);
    return widget && clickMenuPath(widget, path);
}

bool Designer::chooseFromMenuBar(const QStringList& path)
{
    activate();
    auto* bar = window_->menuBar();
    QAction* menu = nullptr;
    for (auto* action : bar->actions())
        if (plainText(action->text()) == path.value(0))
            menu = action;
    if (!menu || !menu->menu())
        return fail("no menu " + path.value(0));
    QTest::mouseClick(bar, Qt::LeftButton, Qt::NoModifier, bar->actionGeometry(menu).center());
    if (!waitFor([menu] { return menu->menu()->isVisible(); }))
        return fail("the menu " + path.value(0) + " did not open");
    return clickThrough(menu->menu(), path.mid(1));
}

bool Designer::selectInstruction(int row, Qt::KeyboardModifiers modifiers)
{
    auto* behaviors = qobject_cast<editor::BehaviorEditor*>(window_->editor(FeatureKind::Behavior));
    return behaviors && clickRow(behaviors->planView(), row, modifiers);
}

bool Designer::addInstruction(const QString& group, const QString& instruction)
{
    return chooseFromMenu("addInstruction", {group, instruction});
}

bool Designer::changeInstruction(const QString& group, const QString& instruction)
{
    return chooseFromMenu("instructionMenuButton", {group, instruction});
}

bool Designer::pressOnPlan(const QKeySequence& key)
{
    auto* behaviors = qobject_cast<editor::BehaviorEditor*>(window_->editor(FeatureKind::Behavior));
    if (!behaviors || key.isEmpty())
        return false;
    auto* view = behaviors->planView();
    view->setFocus();
    QTest::keySequence(view, key);
    return true;
}

}  // namespace somod::guitest
