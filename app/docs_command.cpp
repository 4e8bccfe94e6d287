#include "docs_command.h"

#include "io/files.h"
#include "style/param_docs.h"
#include "style/style.h"

#include <cstdio>
#include <stdexcept>

namespace easel::app {

int runDocs(const Options& o) {
    const std::optional<std::string> text = paramReference(o.style);
    if (!text) {
        std::string names = "framework";
        for (const auto& s : styleDecls())
            if (s.name != "framework") names += ", " + s.name;
        throw std::runtime_error("--style: unknown style '" + o.style + "' (known: " + names + ")");
    }
    if (o.update.empty()) {
        std::fputs(text->c_str(), stdout);
        return 0;
    }
    const std::string page = readFileText(o.update);
    const auto updated = replaceGeneratedBlock(page, o.style, *text);
    if (!updated)
        throw std::runtime_error(o.update + ": no generated block (a line '" + generatedBlockBegin(o.style) +
                                 "' and a later line '" + kGeneratedBlockEnd + "')");
    if (*updated != page) writeTextFileAtomically(o.update, *updated);
    return 0;
}

} // namespace easel::app
