#include "commandeditor.h"

#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <cmath>

#include "editorwidgets.h"

namespace somod::editor {
namespace {

enum Key : MergeKey { actionKey = 1, partKey, iniKey, endKey, incKey };

constexpr double framesPerSecond = 25;  // the runtime's default step (SPEC section 5)

const CommandLine& lineAt(const Document* document, int index)
{
    return document->object().commands[static_cast<std::size_t>(index)];
}

}  // namespace

CommandEditor::CommandEditor(Document* document, QWidget* parent)
    : FeatureEditor(document, FeatureKind::Command, parent), name_(createNameField(QStringLiteral("commandName"))),
      action_(new NameChooser), part_(new NameChooser), ini_(new NumberSpinBox(-1e9, 1e9, 6, 0.05)),
      end_(new NumberSpinBox(-1e9, 1e9, 6, 0.05)), inc_(new NumberSpinBox(-1e9, 1e9, 6, 0.005)),
      duration_(new QLabel), lines_(new QLabel), diagnostics_(new DiagnosticsLabel)
{
    action_->setObjectName(QStringLiteral("commandAction"));
    part_->setObjectName(QStringLiteral("commandPart"));
    ini_->setObjectName(QStringLiteral("commandIni"));
    end_->setObjectName(QStringLiteral("commandEnd"));
    inc_->setObjectName(QStringLiteral("commandInc"));
    duration_->setObjectName(QStringLiteral("commandDuration"));
    lines_->setObjectName(QStringLiteral("commandLines"));
    lines_->setWordWrap(true);
    diagnostics_->setObjectName(QStringLiteral("commandDiagnostics"));
    ini_->setToolTip(tr("The action's parameter when the command starts (0: where the part is placed)"));
    end_->setToolTip(tr("The parameter the command stops at (1: the action done)"));
    inc_->setToolTip(tr("How much the parameter changes each frame, towards end; greater than 0"));
    for (auto* field : {ini_, end_, inc_})
        field->setSizePolicy(QSizePolicy::Fixed, QSizePolicy::Fixed);

    auto* form = new QFormLayout;
    setUpForm(form);
    form->addRow(tr("Name:"), name_);
    form->addRow(tr("Action:"), action_);
    form->addRow(tr("Part:"), part_);
    form->addRow(tr("Ini:"), ini_);
    form->addRow(tr("End:"), end_);
    form->addRow(tr("Inc (per frame):"), inc_);
    form->addRow(QString(), duration_);
    form->addRow(tr("Runs with:"), lines_);
    auto* layout = layOutEditor(this, diagnostics_);
    layout->addLayout(form);
    layout->addStretch();

    connect(action_, &NameChooser::nameEdited, this, [this](const QString& name) {
        edit(tr("Change the action of %1"), actionKey, [&](CommandLine& c) { c.action = name.toStdString(); });
    });
    connect(part_, &NameChooser::nameEdited, this, [this](const QString& name) {
        edit(tr("Change the part of %1"), partKey, [&](CommandLine& c) { c.part = name.toStdString(); });
    });
    connect(ini_, &QDoubleSpinBox::valueChanged, this, [this](double value) {
        edit(tr("Change the ini of %1"), iniKey, [&](CommandLine& c) { c.ini = value; });
    });
    connect(end_, &QDoubleSpinBox::valueChanged, this, [this](double value) {
        edit(tr("Change the end of %1"), endKey, [&](CommandLine& c) { c.end = value; });
    });
    connect(inc_, &QDoubleSpinBox::valueChanged, this, [this](double value) {
        edit(tr("Change the inc of %1"), incKey, [&](CommandLine& c) { c.inc = value; });
    });
}

template <typename Change>
void CommandEditor::edit(const QString& text, MergeKey key, Change&& change)
{
    if (refreshing() || index() < 0)
        return;
    editFeature<FeatureKind::Command>(document(), index(), text.arg(toQString(lineAt(document(), index()).name)),
                                      key, std::forward<Change>(change));
}

void CommandEditor::refresh()
{
    if (index() < 0) {
        name_->clear();
        duration_->clear();
        lines_->clear();
        diagnostics_->showDiagnostics({});
        return;
    }
    const auto& object = document()->object();
    const CommandLine& line = lineAt(document(), index());
    setTextIfChanged(name_, toQString(line.name));
    action_->setNames(featureNames(object, FeatureKind::Action));
    action_->setName(toQString(line.action));
    part_->setNames(featureNames(object, FeatureKind::Part));
    part_->setName(toQString(line.part));
    ini_->display(line.ini);
    end_->display(line.end);
    inc_->display(line.inc);

    const double span = std::fabs(line.end - line.ini);
    if (span == 0)
        duration_->setText(tr("Moves nothing: ini equals end."));
    else if (!(line.inc > 0))
        duration_->setText(tr("Never ends: inc must be greater than 0."));
    else {
        const double frames = std::ceil(span / line.inc);
        const QString seconds = QLocale().toString(std::round(frames / framesPerSecond * 10) / 10);
        if (frames > 1e9)
            duration_->setText(tr("Takes too long to end."));
        else if (frames == 1)
            duration_->setText(tr("Takes 1 frame, %1 s at %2 frames per second.").arg(seconds).arg(framesPerSecond));
        else
            duration_->setText(tr("Takes %1 frames, %2 s at %3 frames per second.")
                                   .arg(QLocale().toString(frames, 'f', 0), seconds)
                                   .arg(framesPerSecond));
    }
    // The other lines with this name run together with this one (DoCmd).
    QStringList others;
    for (std::size_t i = 0; i < object.commands.size(); ++i) {
        const auto& other = object.commands[i];
        if (static_cast<int>(i) != index() && other.name == line.name)
            others << tr("%1 on %2").arg(toQString(other.action), toQString(other.part));
    }
    lines_->setText(others.isEmpty() ? tr("no other line") : others.join(QStringLiteral(", ")));
    diagnostics_->showDiagnostics(document()->diagnosticsAbout(kind(), index()));
}

}  // namespace somod::editor
