// The manual's parameter reference is generated from the declarations (style/param_docs.h): every style's
// page (docs/<style>.md, the framework's in docs/styles.md) holds the generated block as the generator
// writes it now, so a declared parameter cannot be missing from the docs. To refresh a page after a
// declaration changes: easel docs params --style NAME --update docs/NAME.md
#include "style/param_docs.h"
#include "style/style.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

using namespace easel;

namespace {

std::string pageFor(const std::string& style) {
    return std::string(EASEL_SOURCE_DIR) + "/docs/" + (style == "framework" ? "styles" : style) + ".md";
}

std::string readText(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

} // namespace

TEST(ParamDocs, EveryStylePageHoldsTheGeneratedReference) {
    for (const StyleDecl& style : styleDecls()) {
        SCOPED_TRACE(style.name);
        const std::string path = pageFor(style.name);
        const std::string page = readText(path);
        ASSERT_FALSE(page.empty()) << path << " is missing";
        const auto block = generatedBlock(page, style.name);
        ASSERT_TRUE(block) << path << " has no line '" << generatedBlockBegin(style.name) << "'";
        const auto expected = paramReference(style.name);
        ASSERT_TRUE(expected);
        EXPECT_EQ(*block, *expected) << path << " is out of date: run easel docs params --style "
                                     << style.name << " --update " << path;
        const ParamSet& params = style.name == "framework" ? frameworkDecl().params : style.params;
        for (const ParamDecl& d : params.decls())
            EXPECT_NE(block->find("`" + d.name + "`"), std::string::npos) << d.name << " is not documented";
    }
}

TEST(ParamDocs, TheReferenceNamesEveryParameterAndChannel) {
    const StyleDecl* wc = findStyle("watercolor");
    ASSERT_TRUE(wc);
    const std::string ref = *paramReference("watercolor");
    for (const ParamDecl& d : wc->params.decls()) {
        EXPECT_NE(ref.find("`" + d.name + "`"), std::string::npos) << d.name;
        if (!d.description.empty()) {
            EXPECT_NE(ref.find(d.description.substr(0, 20)), std::string::npos) << d.name;
        }
    }
    for (int i = 0; i < kControlChannelCount; ++i)
        EXPECT_NE(ref.find("`" + std::string(controlChannelName(ControlChannel::fromIndex(i))) + "`"),
                  std::string::npos);
    EXPECT_FALSE(paramReference("no-such-style"));
}

TEST(ParamDocs, ReplacingTheBlockKeepsTheRestOfThePage) {
    const std::string page = "# Oil\n\nintro\n\n" + generatedBlockBegin("oil") + "\nold table\n" +
                             kGeneratedBlockEnd + "\n\nafter\n";
    const auto out = replaceGeneratedBlock(page, "oil", "new table\n");
    ASSERT_TRUE(out);
    EXPECT_EQ(*out, "# Oil\n\nintro\n\n" + generatedBlockBegin("oil") + "\nnew table\n" + kGeneratedBlockEnd +
                        "\n\nafter\n");
    EXPECT_EQ(*generatedBlock(*out, "oil"), "new table\n");
    EXPECT_FALSE(replaceGeneratedBlock("no block here", "oil", "x"));
    EXPECT_FALSE(generatedBlock(page, "charcoal"));
}
