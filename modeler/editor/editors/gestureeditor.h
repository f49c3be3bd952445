#pragma once

#include <QStringList>

#include "../undocommands.h"
#include "featureeditor.h"

class QCheckBox;
class QComboBox;
class QLineEdit;

namespace somod::editor {

class DiagnosticsLabel;
class MatrixEditor;
class NameChooser;
class NumberSpinBox;

// A gesture (thesis figure 4.7): hand shape and hand matrix, the action algorithm that
// performs it, the part it manipulates and whether the hand follows, takes or puts it.
class GestureEditor final : public FeatureEditor {
    Q_OBJECT
public:
    explicit GestureEditor(Document* document, QWidget* parent = nullptr);

    // The hand shapes offered (files may name others).
    static QStringList handShapes();
    // The action algorithms offered: the built-in ones, and one per file in a resources/actions
    // folder when there is one (thesis 4.4.3: somod scans a folder of descriptions).
    static QStringList actionAlgorithms();

protected:
    void refresh() override;

private:
    template <typename Change>
    void edit(const QString& text, MergeKey key, Change&& change);

    QLineEdit* name_;
    NameChooser* handShape_;
    QComboBox* modeledFor_;
    NameChooser* algorithm_;
    NameChooser* part_;
    QCheckBox* follow_;
    QCheckBox* take_;
    QCheckBox* put_;
    NumberSpinBox* parameter_;
    MatrixEditor* hand_;
    DiagnosticsLabel* diagnostics_;
};

}  // namespace somod::editor
