#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "somod/formats/legacyformat.h"
#include "somod/runtime/definition.h"
#include "somod/runtime/kinematicactor.h"
#include "somod/runtime/scene.h"
#include "testpaths.h"

namespace somod::runtime::test {

// A definition from .so text, failing the test when it does not read or validate.
inline std::shared_ptr<const Definition> compileText(const std::string& text)
{
    auto read = LegacyFormat().read(text, "test.so");
    for (const auto& d : read.diagnostics)
        EXPECT_NE(d.severity, Severity::Error) << d.toString();
    if (!read.ok())
        return nullptr;
    std::vector<Diagnostic> diagnostics;
    auto definition = Definition::compile(std::move(*read.object), "test.so", diagnostics);
    for (const auto& d : diagnostics)
        EXPECT_NE(d.severity, Severity::Error) << d.toString();
    return definition;
}

inline std::shared_ptr<const Definition> compileTemplate(const std::string& name)
{
    std::vector<Diagnostic> diagnostics;
    auto definition = Definition::compile(somod::test::readObject(somod::test::templatePath(name)), name + ".so",
                                          diagnostics);
    EXPECT_TRUE(definition) << name;
    return definition;
}

inline double variable(const Scene& scene, std::uint32_t instance, const std::string& name)
{
    const auto& definition = scene.instance(instance).definition();
    const auto index = definition.names().find(FeatureKind::Variable, name);
    EXPECT_TRUE(index) << name;
    return index ? scene.instance(instance).variables[*index] : 0;
}

inline std::uint32_t request(Scene& scene, std::uint32_t instance, const std::string& behavior,
                             std::optional<std::uint32_t> user = std::nullopt)
{
    std::string error;
    const auto id = scene.request(instance, behavior, user, error);
    EXPECT_TRUE(id) << error;
    return id.value_or(0);
}

// Steps until every request has ended, at most `frames` frames; returns the frames run.
inline std::int64_t runUntilIdle(Scene& scene, std::int64_t frames = 10000)
{
    const auto start = scene.frame();
    for (std::int64_t i = 0; i < frames; ++i) {
        scene.step();
        if (scene.idle())
            break;
    }
    return scene.frame() - start;
}

}  // namespace somod::runtime::test
