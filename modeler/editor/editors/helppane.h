#pragma once

#include <QTextBrowser>
#include <string_view>

namespace somod::editor {

// The catalog's help text as HTML: its <name> parameters in italics.
QString helpHtml(std::string_view help);

// The catalog's help of one instruction (thesis figure 4.10): what it does, its parameters
// and their kinds, and whether it is a user, long or indexed instruction.
class HelpPane final : public QTextBrowser {
    Q_OBJECT
public:
    explicit HelpPane(QWidget* parent = nullptr);

    // Shows the help of instruction `name`; empty: how to get help.
    void showInstruction(const QString& name);
    const QString& shownInstruction() const { return shown_; }

private:
    QString shown_;
};

}  // namespace somod::editor
