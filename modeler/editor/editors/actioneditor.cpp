#include "actioneditor.h"

#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QVBoxLayout>
#include <numbers>

#include "editorwidgets.h"
#include "matrixeditor.h"

namespace somod::editor {
namespace {

enum Key : MergeKey { centerKey = 1, axisKey = centerKey + 3, angleKey = axisKey + 3, matrixKey };

constexpr double degrees = 180.0 / std::numbers::pi;

QLabel* explanation(const QString& text)
{
    auto* label = new QLabel(text);
    label->setWordWrap(true);
    return label;
}

const Action& actionAt(const Document* document, int index)
{
    return document->object().actions[static_cast<std::size_t>(index)];
}

}  // namespace

ActionEditor::ActionEditor(Document* document, QWidget* parent)
    : FeatureEditor(document, FeatureKind::Action, parent), name_(createNameField(QStringLiteral("actionName"))),
      type_(new QComboBox), matrixBox_(new QGroupBox(tr("Transform at parameter 1"))), matrix_(new MatrixEditor),
      rotation_(new QGroupBox(tr("Rotation at parameter 1"))),
      angle_(new NumberSpinBox(-1e6, 1e6, 6, 1)), diagnostics_(new DiagnosticsLabel)
{
    type_->setObjectName(QStringLiteral("actionType"));
    type_->addItem(tr("Matrix"), static_cast<int>(ActionType::Matrix));
    type_->addItem(tr("Rotation"), static_cast<int>(ActionType::Rotation));
    matrix_->setObjectName(QStringLiteral("actionMatrix"));
    createTriple(center_, QStringLiteral("actionCenter"), 1e8, 6, 10);
    createTriple(axis_, QStringLiteral("actionAxis"), 1e6, 6, 0.1);
    angle_->setObjectName(QStringLiteral("actionAngle"));
    angle_->setSizePolicy(QSizePolicy::Fixed, QSizePolicy::Fixed);
    angle_->setToolTip(tr("Degrees, counter-clockwise looking down the axis; files keep radians"));
    diagnostics_->setObjectName(QStringLiteral("actionDiagnostics"));

    // Each type's data in its own box, so that the two read alike.
    auto* matrixBox = new QVBoxLayout(matrixBox_);
    matrixBox->addWidget(explanation(tr("The part moves from where it is to this transform as a command takes "
                                        "the parameter from 0 to 1.")));
    matrixBox->addWidget(matrix_);
    auto* rotationForm = new QFormLayout(rotation_);
    setUpForm(rotationForm);
    rotationForm->addRow(explanation(tr("The part turns about the axis through the centre, by the angle at "
                                        "parameter 1.")));
    rotationForm->addRow(tr("Centre (mm):"), tripleRow(center_[0], center_[1], center_[2]));
    rotationForm->addRow(tr("Axis:"), tripleRow(axis_[0], axis_[1], axis_[2]));
    rotationForm->addRow(tr("Angle (\u00b0):"), angle_);

    auto* form = new QFormLayout;
    setUpForm(form);
    form->addRow(tr("Name:"), name_);
    form->addRow(tr("Type:"), type_);
    auto* layout = layOutEditor(this, diagnostics_);
    layout->addLayout(form);
    layout->addWidget(matrixBox_);
    layout->addWidget(rotation_);
    layout->addStretch();

    connect(type_, &QComboBox::currentIndexChanged, this, [this] {
        const auto type = static_cast<ActionType>(type_->currentData().toInt());
        edit(type == ActionType::Matrix ? tr("Make %1 a matrix action") : tr("Make %1 a rotation"), 0,
             [&](Action& a) { a.type = type; });
    });
    connect(matrix_, &MatrixEditor::edited, this, [this](const Matrix4& matrix, int field) {
        edit(tr("Change the matrix of %1"), matrixKey + field, [&](Action& a) { a.matrix = matrix; });
    });
    for (int i = 0; i < 3; ++i) {
        connect(center_[i], &QDoubleSpinBox::valueChanged, this, [this, i](double value) {
            edit(tr("Move the centre of %1"), centerKey + i,
                 [&](Action& a) { a.center[static_cast<std::size_t>(i)] = value; });
        });
        connect(axis_[i], &QDoubleSpinBox::valueChanged, this, [this, i](double value) {
            edit(tr("Change the axis of %1"), axisKey + i,
                 [&](Action& a) { a.axis[static_cast<std::size_t>(i)] = value; });
        });
    }
    connect(angle_, &QDoubleSpinBox::valueChanged, this, [this](double value) {
        edit(tr("Change the angle of %1"), angleKey, [&](Action& a) { a.angle = value / degrees; });
    });
}

template <typename Change>
void ActionEditor::edit(const QString& text, MergeKey key, Change&& change)
{
    if (refreshing() || index() < 0)
        return;
    editFeature<FeatureKind::Action>(document(), index(), text.arg(toQString(actionAt(document(), index()).name)),
                                     key, std::forward<Change>(change));
}

void ActionEditor::refresh()
{
    if (index() < 0) {
        name_->clear();
        diagnostics_->showDiagnostics({});
        return;
    }
    const Action& action = actionAt(document(), index());
    setTextIfChanged(name_, toQString(action.name));
    const bool matrix = action.type == ActionType::Matrix;
    setCurrentIndexIfChanged(type_, type_->findData(static_cast<int>(action.type)));
    matrixBox_->setVisible(matrix);
    rotation_->setVisible(!matrix);
    matrix_->setMatrix(action.matrix);
    for (std::size_t i = 0; i < 3; ++i) {
        center_[i]->display(action.center[i]);
        axis_[i]->display(action.axis[i]);
    }
    angle_->display(action.angle * degrees);
    diagnostics_->showDiagnostics(document()->diagnosticsAbout(kind(), index()));
}

}  // namespace somod::editor
