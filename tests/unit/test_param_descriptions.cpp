// Every parameter an artist can touch says what it does (issue 14: tooltips from the declarations): the
// framework's, every registered style's and the materials', proxies' and NoiseFX's. A style added without
// its descriptions fails here, naming the parameter.
#include "style/material_decl.h"
#include "style/style.h"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace easel;

namespace {
void expectDescribed(const ParamSet& set, const std::string& where) {
    for (const ParamDecl& d : set.decls()) {
        EXPECT_GE(d.description.size(), 20u) << where << ": '" << d.name << "' has no description";
        EXPECT_NE(d.description, d.label) << where << ": '" << d.name << "' only repeats its label";
    }
}
} // namespace

TEST(ParamDescriptions, EveryDeclaredParameterIsDescribed) {
    expectDescribed(frameworkDecl().params, "framework");
    for (const StyleDecl& s : styleDecls()) expectDescribed(s.params, s.name);
    expectDescribed(painterlyParams(), "painterly material");
    expectDescribed(proxyParams(), "proxy material");
    expectDescribed(noiseParams(), "NoiseFX");
}

TEST(ParamDescriptions, DescribingAnUndeclaredParameterIsRefusedByName) {
    ParamSet set({floatParam("known", "Known", 0.0, 0.0, 1.0, 0.0, 1.0)});
    set.describe("known", "A known parameter.");
    EXPECT_EQ(set.find("known")->description, "A known parameter.");
    try {
        set.describe("typo", "text");
        FAIL() << "describe accepted an undeclared name";
    } catch (const std::logic_error& e) {
        EXPECT_NE(std::string(e.what()).find("'typo'"), std::string::npos) << e.what();
    }
}
