#pragma once

#include <QApplication>
#include <QSettings>
#include <QString>
#include <QStringList>
#include <QTemporaryDir>
#include <QTest>
#include <QWidget>
#include <memory>

#include "mainwindow.h"

class QAbstractItemView;
class QAction;
class QMenu;

namespace somod::guitest {

// Drives somod's main window as a designer does: clicks on the real lists, buttons, menus and
// popups, and keys typed into the real fields, found by their object names. Each step returns
// false, with a warning saying why, when the window did not let it happen.
class Designer {
public:
    explicit Designer(editor::MainWindow* window) : window_(window) {}

    // Closes a dock of the window when it has one ("objectViewDock").
    void closeDock(const QString& name);

    // The main window: the type list on the left, the feature list and its buttons.
    bool showKind(FeatureKind kind);
    bool showDescription();
    bool selectFeature(FeatureKind kind, int row);
    // Add under the list, then Rename... to `name` in the rename dialog.
    bool add(FeatureKind kind, const QString& name);
    bool rename(const QString& name);
    bool duplicate();
    bool remove();
    bool moveUp();
    bool moveDown();
    // The entries of `path` in the window's menu bar ("File", "Save As...").
    bool chooseFromMenuBar(const QStringList& path);
    // File, Save As..., the path typed into the file dialog.
    bool saveAs(const QString& path);
    // The toolbar's Undo and Redo; false when it is disabled.
    bool undo();
    bool redo();

    // The editor shown on the right (the description editor, or the current kind's).
    QWidget* editor() const;
    // A widget of that editor by object name; null (with a warning) when there is none.
    template <typename W = QWidget>
    W* field(const QString& name) const
    {
        return qobject_cast<W*>(findField(name));
    }
    // Clicks into a field (a line edit, spin box, editable combo box, text box), selects what
    // it shows and types `text`.
    bool type(const QString& name, const QString& text);
    // Opens a combo box's list and clicks the entry `item`.
    bool choose(const QString& name, const QString& item);
    // Types `typed` over what a field with completion shows and clicks `item` in the completion
    // popup.
    bool complete(const QString& name, const QString& typed, const QString& item);
    bool click(const QString& name);
    bool setChecked(const QString& name, bool checked);
    // Clicks a button that opens a menu, then the entries of `path` (submenus, then the item).
    bool chooseFromMenu(const QString& button, const QStringList& path);

    // The behavior editor: a click on a row of the plan, and the catalog's menus.
    bool selectInstruction(int row, Qt::KeyboardModifiers modifiers = Qt::NoModifier);
    bool addInstruction(const QString& group, const QString& instruction);
    bool changeInstruction(const QString& group, const QString& instruction);
    // A key pressed where the plan is (Delete, Ctrl+C, Ctrl+V...).
    bool pressOnPlan(const QKeySequence& key);

    editor::MainWindow* window() const { return window_; }

private:
    void activate() const;
    QWidget* findField(const QString& name) const;
    bool clickRow(QAbstractItemView* view, int row, Qt::KeyboardModifiers modifiers = Qt::NoModifier);
    bool clickListButton(QAction* action);
    bool clickToolBar(const QKeySequence& shortcut);
    QAction* windowAction(const QKeySequence& shortcut) const;

    editor::MainWindow* window_;
};

// A test of the main window as a designer uses it: a window on an empty document for each test
// function, with its Designer; the 3D view closed (software OpenGL under Xvfb draws slowly,
// and these tests are about the editors).
class DesignerTest : public QObject {
    Q_OBJECT

protected:
    Designer& d() { return *designer_; }
    editor::MainWindow* window() const { return window_.get(); }
    const SmartObject& object() const { return window_->document()->object(); }
    QString folder() const { return folder_.path(); }

private slots:
    void init();
    void cleanup();

private:
    QTemporaryDir folder_;
    std::unique_ptr<editor::MainWindow> window_;
    std::unique_ptr<Designer> designer_;
};

// Runs the test functions of `Test` in an application of its own, with settings of its own.
template <typename Test>
int runTest(int argc, char** argv, const char* name)
{
    QApplication app(argc, argv);
    QApplication::setOrganizationName("somod-tests");
    QApplication::setApplicationName(QString("somod-gui-tests-") + name);
    QSettings().clear();
    Test test;
    return QTest::qExec(&test, argc, argv);
}

// Clicks `button` and, in the menu it opens (and its submenus), the entries of `path`.
bool clickMenuPath(QWidget* button, const QStringList& path);

}  // namespace somod::guitest
