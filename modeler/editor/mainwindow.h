#pragma once

#include <QMainWindow>
#include <QPointer>
#include <array>
#include <memory>

#include "document.h"

class QAction;
class QIcon;
class QListView;
class QListWidget;
class QStackedWidget;
class QUndoView;
class QMenu;

namespace somod::view {
class ObjectView;
}

namespace somod::editor {

class DescriptionEditor;
class DiagnosticsPanel;
class FeatureEditor;
class FeatureListModel;
class PreviewPanel;
class Recovery;

// somod's icon, every size of resources/icons/somod-SIZE.png (compiled in as :/icons): the
// window's, the About box's, and the application's (modeler/app/main.cpp).
QIcon applicationIcon();
// What the About box says: the version (somod::version), what somod is, after whom.
QString aboutText();

// somod's main window (thesis figure 4.3): features organised by type, a list per type with
// add, duplicate, rename, delete and reorder, the editor of the selected feature, and docks
// for the diagnostics and the undo history.
class MainWindow final : public QMainWindow {
    Q_OBJECT
public:
    // `recoveryFolder` is where unsaved work is kept while editing (empty: the default).
    explicit MainWindow(const QString& recoveryFolder = {}, QWidget* parent = nullptr);
    ~MainWindow() override;

    Document* document() const { return document_.get(); }
    // Opens a file; reports what is wrong with it when it cannot.
    bool openFile(const QString& path);
    bool saveFile(const QString& path);
    // Offers to restore the work of a session that ended without saving (asking first when
    // `ask`); true when it did.
    bool recoverUnsavedWork(bool ask = true);

    // Selects a feature in its list and shows its editor; kind -1 is the description.
    void select(FeatureKind kind, int index, int instruction = -1);
    FeatureKind currentKind() const;
    int currentIndex() const;
    bool showingDescription() const;

    QListWidget* kindList() const { return kinds_; }
    QListView* featureList(FeatureKind kind) const;
    QWidget* editor(FeatureKind kind) const;
    DescriptionEditor* descriptionEditor() const { return descriptionEditor_; }
    DiagnosticsPanel* diagnosticsPanel() const { return diagnostics_; }
    Recovery* recovery() const { return recovery_.get(); }
    view::ObjectView* objectView() const { return objectView_; }
    PreviewPanel* preview() const { return preview_; }

    QAction* addAction() const { return addFeature_; }
    QAction* duplicateAction() const { return duplicateFeature_; }
    QAction* renameAction() const { return renameFeature_; }
    QAction* deleteAction() const { return deleteFeature_; }
    QAction* moveUpAction() const { return moveUp_; }
    QAction* moveDownAction() const { return moveDown_; }
    QAction* aboutAction() const { return aboutAction_; }

public slots:
    void newDocument();
    void open();
    bool save();
    bool saveAs();

protected:
    void closeEvent(QCloseEvent* event) override;

private:
    void createActions();
    void createMenus();
    void createDocks();
    void setDocument(std::unique_ptr<Document> document);
    void updateTitle();
    void updateActions();
    bool maybeSave();
    void addRecentFile(const QString& path);
    void updateRecentMenu();
    void showKind(int row);

    void addCurrent();
    void duplicateCurrent();
    void renameCurrent();
    void deleteCurrent();
    void moveCurrent(int delta);

    std::unique_ptr<Document> document_;
    QListWidget* kinds_ = nullptr;
    QStackedWidget* lists_ = nullptr;
    QStackedWidget* editors_ = nullptr;
    std::array<QListView*, featureKindCount> listViews_{};
    std::array<FeatureListModel*, featureKindCount> models_{};
    std::array<FeatureEditor*, featureKindCount> featureEditors_{};
    DescriptionEditor* descriptionEditor_ = nullptr;
    DiagnosticsPanel* diagnostics_ = nullptr;
    QUndoView* undoView_ = nullptr;
    view::ObjectView* objectView_ = nullptr;
    PreviewPanel* preview_ = nullptr;
    std::unique_ptr<Recovery> recovery_;

    QAction* newAction_ = nullptr;
    QAction* openAction_ = nullptr;
    QAction* saveAction_ = nullptr;
    QAction* saveAsAction_ = nullptr;
    QAction* closeAction_ = nullptr;
    QAction* quitAction_ = nullptr;
    QAction* undoAction_ = nullptr;
    QAction* redoAction_ = nullptr;
    QAction* addFeature_ = nullptr;
    QAction* duplicateFeature_ = nullptr;
    QAction* renameFeature_ = nullptr;
    QAction* deleteFeature_ = nullptr;
    QAction* moveUp_ = nullptr;
    QAction* moveDown_ = nullptr;
    QAction* aboutAction_ = nullptr;
    QMenu* recentMenu_ = nullptr;
    QMenu* viewMenu_ = nullptr;
};

}  // namespace somod::editor
