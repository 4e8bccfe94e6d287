#pragma once
// The parameter reference of the manual, generated from the declarations so that it cannot drift from
// them: `easel docs params --style NAME` prints it, `--update FILE` writes it between the markers of a
// page (docs/<style>.md), and a unit test fails when a page's block differs from what the declarations say.
#include <optional>
#include <string>

namespace easel {

// The reference of a style ("framework": the framework's own parameters, shared by every style): a table
// of every declared parameter (name, label, group, type, default, slider and typed ranges, unit, what it
// does), then, for a style, what it calls each of the twelve control channels and whether it reads them.
// nullopt for an unknown style.
std::optional<std::string> paramReference(const std::string& style);

// The generated block's markers in a Markdown page.
std::string generatedBlockBegin(const std::string& style);
inline constexpr const char* kGeneratedBlockEnd = "<!-- END generated -->";

// The text between the markers of `style`'s block in `page` (without the marker lines), or nullopt when the
// page has no such block.
std::optional<std::string> generatedBlock(const std::string& page, const std::string& style);
// `page` with that block's text replaced by `content`; nullopt when the page has no such block.
std::optional<std::string> replaceGeneratedBlock(const std::string& page, const std::string& style,
                                                 const std::string& content);

} // namespace easel
