#include "variableeditor.h"

#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>

#include "editorwidgets.h"
#include "somod/common/references.h"

namespace somod::editor {
namespace {

enum Key : MergeKey { valueKey = 1 };

constexpr int listedUsages = 12;

}  // namespace

VariableEditor::VariableEditor(Document* document, QWidget* parent)
    : FeatureEditor(document, FeatureKind::Variable, parent), name_(createNameField(QStringLiteral("variableName"))),
      value_(new NumberSpinBox(-1e12, 1e12, 6, 1)), usages_(new QLabel), diagnostics_(new DiagnosticsLabel)
{
    value_->setObjectName(QStringLiteral("variableValue"));
    value_->setSizePolicy(QSizePolicy::Fixed, QSizePolicy::Fixed);
    value_->setToolTip(tr("The value the variable has when the object is loaded"));
    usages_->setObjectName(QStringLiteral("variableUsages"));
    usages_->setWordWrap(true);
    usages_->setTextFormat(Qt::RichText);
    usages_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    diagnostics_->setObjectName(QStringLiteral("variableDiagnostics"));

    auto* form = new QFormLayout;
    setUpForm(form);
    form->addRow(tr("Name:"), name_);
    form->addRow(tr("Initial value:"), value_);
    form->addRow(tr("Used in:"), usages_);
    auto* layout = layOutEditor(this, diagnostics_);
    layout->addLayout(form);
    layout->addStretch();

    connect(value_, &QDoubleSpinBox::valueChanged, this, [this](double value) {
        if (refreshing() || index() < 0)
            return;
        const auto& variable = this->document()->object().variables[static_cast<std::size_t>(index())];
        editFeature<FeatureKind::Variable>(this->document(), index(),
                                           tr("Change the initial value of %1").arg(toQString(variable.name)),
                                           valueKey, [&](Variable& v) { v.value = value; });
    });
}

void VariableEditor::refresh()
{
    if (index() < 0) {
        name_->clear();
        usages_->clear();
        diagnostics_->showDiagnostics({});
        return;
    }
    const Variable& variable = document()->object().variables[static_cast<std::size_t>(index())];
    setTextIfChanged(name_, toQString(variable.name));
    value_->display(variable.value);
    const auto used = usages(document()->object(), FeatureKind::Variable, variable.name);
    QStringList places;
    for (std::size_t i = 0; i < used.size() && i < listedUsages; ++i)
        places << toQString(used[i].description).toHtmlEscaped();
    if (used.size() > listedUsages)
        places << tr("and %1 more").arg(used.size() - listedUsages);
    usages_->setText(places.isEmpty() ? tr("nothing yet") : places.join(QStringLiteral("<br>")));
    diagnostics_->showDiagnostics(document()->diagnosticsAbout(kind(), index()));
}

}  // namespace somod::editor
