#include "helppane.h"

#include <QRegularExpression>

#include "instructionform.h"
#include "somod/common/catalog.h"

namespace somod::editor {
namespace {

QString fromView(std::string_view text)
{
    return QString::fromUtf8(text.data(), static_cast<qsizetype>(text.size()));
}

QString kindText(const ParamSpec& param)
{
    switch (param.kind) {
    case ParamKind::Variable: return HelpPane::tr("a variable");
    case ParamKind::Value: return HelpPane::tr("a number");
    case ParamKind::Position: return HelpPane::tr("a position");
    case ParamKind::PositionList: return HelpPane::tr("positions, separated by commas");
    case ParamKind::Gesture: return HelpPane::tr("a gesture");
    case ParamKind::Hand: return HelpPane::tr("LeftHand or RightHand");
    case ParamKind::Part: return HelpPane::tr("a part");
    case ParamKind::Command: return HelpPane::tr("a command");
    case ParamKind::Behavior: return HelpPane::tr("a behavior");
    case ParamKind::Text: return HelpPane::tr("text, to the end of the line");
    }
    return {};
}

}  // namespace

QString helpHtml(std::string_view help)
{
    static const QRegularExpression parameter("&lt;(\\w+)&gt;");
    return fromView(help).toHtmlEscaped().replace(parameter, "<i>\\1</i>");
}

HelpPane::HelpPane(QWidget* parent) : QTextBrowser(parent)
{
    setObjectName("helpPane");
    setOpenLinks(false);
    showInstruction({});
}

void HelpPane::showInstruction(const QString& name)
{
    shown_ = name;
    if (name.isEmpty()) {
        setHtml(tr("<p>Select an instruction of the plan, or point at one in the instruction menus, to read "
                   "what it does.</p>"));
        return;
    }
    const std::string key = name.toStdString();
    const InstructionSpec* spec = findInstruction(key);
    if (!spec) {
        QString html = tr("<h3>%1</h3><p>This is not an instruction of the catalog.</p>").arg(name.toHtmlEscaped());
        if (const InstructionSpec* near = Catalog::instance().findIgnoringCase(key))
            html += tr("<p>Did you mean <b>%1</b>? Letter case matters.</p>").arg(fromView(near->name));
        setHtml(html);
        return;
    }
    QString signature = "<b>" + fromView(spec->name) + "</b>";
    QString rows;
    for (const auto& param : spec->params) {
        const QString paramName = fromView(param.name);
        signature += param.optional ? " [<i>" + paramName + "</i>]" : " <i>" + paramName + "</i>";
        QString what = kindText(param);
        if (param.optional)
            what += tr(", may be left out");
        if (param.returnValue)
            what += tr(", a result: UseIndex leaves it alone");
        rows += QString("<tr><td><i>%1</i>&nbsp;&nbsp;</td><td>%2</td></tr>").arg(paramName, what);
    }
    QStringList traits{tr("group %1").arg(CatalogMenu::groupTitle(spec->group))};
    if (spec->user)
        traits << tr("a user instruction");
    traits << (spec->isLong ? tr("long: takes frames") : tr("local: no time passes"));
    if (spec->indexed)
        traits << tr("changed by UseIndex");
    QString html = QString("<h3>%1</h3><p><code>%2</code></p><p>%3</p>")
                       .arg(fromView(spec->name), signature, helpHtml(spec->help));
    if (!rows.isEmpty())
        html += "<table>" + rows + "</table>";
    for (auto& trait : traits)
        trait = trait.toHtmlEscaped();
    html += "<p><small>" + traits.join(" &middot; ") + "</small></p>";
    setHtml(html);
}

}  // namespace somod::editor
