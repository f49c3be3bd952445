#include "descriptioneditor.h"

#include <QFormLayout>
#include <QHeaderView>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include "edits.h"

namespace somod::editor {
namespace {

enum Key { nameKey = 1, intentKey, textsKey };

}  // namespace

DescriptionEditor::DescriptionEditor(Document* document, QWidget* parent)
    : QWidget(parent), document_(document), name_(new QLineEdit), intent_(new QPlainTextEdit),
      texts_(new QTableWidget(0, 2))
{
    name_->setObjectName("descriptionName");
    intent_->setObjectName("descriptionIntent");
    texts_->setObjectName("descriptionTexts");
    texts_->setHorizontalHeaderLabels({tr("Type"), tr("Text")});
    texts_->horizontalHeader()->setStretchLastSection(true);
    auto* addText = new QPushButton(tr("Add text"));
    auto* removeText = new QPushButton(tr("Remove text"));
    addText->setObjectName("descriptionAddText");
    removeText->setObjectName("descriptionRemoveText");
    auto* form = new QFormLayout;
    form->addRow(tr("Name:"), name_);
    form->addRow(tr("Intent:"), intent_);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(texts_);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(addText);
    buttons->addWidget(removeText);
    buttons->addStretch();
    layout->addLayout(buttons);

    connect(name_, &QLineEdit::textEdited, this, [this] { commit(nameKey); });
    connect(intent_, &QPlainTextEdit::textChanged, this, [this] { commit(intentKey); });
    connect(texts_, &QTableWidget::itemChanged, this, [this] { commit(textsKey); });
    connect(addText, &QPushButton::clicked, this, [this] {
        auto description = document_->object().description;
        description.texts.push_back({"general", "", {}});
        changeDescription(document_, description, tr("Add a description text"));
    });
    connect(removeText, &QPushButton::clicked, this, [this] {
        const int row = texts_->currentRow();
        auto description = document_->object().description;
        if (row < 0 || row >= static_cast<int>(description.texts.size()))
            return;
        description.texts.erase(description.texts.begin() + row);
        changeDescription(document_, description, tr("Remove a description text"));
    });
    connect(document, &Document::changed, this, [this](const ChangeEvent& event) {
        if (event.type == ChangeEvent::Type::DescriptionChanged || event.type == ChangeEvent::Type::Reset)
            refresh();
    });
    refresh();
}

void DescriptionEditor::refresh()
{
    refreshing_ = true;
    const auto& description = document_->object().description;
    const auto name = QString::fromStdString(description.name);
    if (name_->text() != name)
        name_->setText(name);
    const auto intent = QString::fromStdString(description.intent);
    if (intent_->toPlainText() != intent)
        intent_->setPlainText(intent);
    texts_->setRowCount(static_cast<int>(description.texts.size()));
    for (int row = 0; row < texts_->rowCount(); ++row) {
        const auto& text = description.texts[static_cast<std::size_t>(row)];
        texts_->setItem(row, 0, new QTableWidgetItem(QString::fromStdString(text.type)));
        texts_->setItem(row, 1, new QTableWidgetItem(QString::fromStdString(text.text)));
    }
    refreshing_ = false;
}

void DescriptionEditor::commit(int key)
{
    if (refreshing_)
        return;
    auto description = document_->object().description;
    description.name = name_->text().toStdString();
    description.intent = intent_->toPlainText().toStdString();
    for (int row = 0; row < texts_->rowCount() && row < static_cast<int>(description.texts.size()); ++row) {
        auto& text = description.texts[static_cast<std::size_t>(row)];
        if (const auto* type = texts_->item(row, 0))
            text.type = type->text().toStdString();
        if (const auto* body = texts_->item(row, 1))
            text.text = body->text().toStdString();
    }
    changeDescription(document_, description, tr("Edit the description"), key);
}

}  // namespace somod::editor
