#pragma once

#include <QHBoxLayout>
#include <QWidget>
#include <memory>

#include "document.h"
#include "guitest.h"
#include "objectview.h"
#include "previewpanel.h"
#include "somod/runtime/scene.h"

namespace somod::guitest {

// The desk open in the 3D view with the Preview dock beside it, shown, as the preview's tests
// rehearse it (one test actor, nothing asked yet).
struct PreviewDesk {
    std::unique_ptr<editor::Document> document;  // outlives the window
    QWidget window;
    view::ObjectView* view = new view::ObjectView;
    editor::PreviewPanel* panel = new editor::PreviewPanel(view);

    PreviewDesk()
    {
        std::vector<Diagnostic> diagnostics;
        document = editor::Document::open(sourcePath("templates/desk/desk.so"), diagnostics);
        auto* layout = new QHBoxLayout(&window);
        layout->addWidget(view, 1);
        layout->addWidget(panel);
        window.resize(1400, 800);
        view->setDocument(document.get());
        panel->setDocument(document.get());
        window.show();
    }
    const runtime::Scene& scene() { return panel->session().player()->scene(); }
};

}  // namespace somod::guitest
