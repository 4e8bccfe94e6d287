#pragma once
// Internal to core/io/preset: what every preset file is read through. The file's size is checked before it
// is read, the JSON is parsed in time linear in its size (nlohmann's ordered_json would look up every key
// among those before it: 100,000 keys took minutes), and the messages are one bounded line each, named by
// the file: errors "<file>: <field>: <problem>", warnings likewise, at most kMaxPresetWarnings of them,
// with all unknown keys in one. Not for use outside core/io/preset/*.cpp.
#include "io/files.h"
#include "io/preset/preset_file.h"
#include "style/param.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace easel::presetio {

using json = nlohmann::json;
using ojson = nlohmann::ordered_json;

inline constexpr int kFormatVersion = 2; // 2: style presets carry "controls"

// Parsing context: the file's name, its warnings (bounded) and the first error.
class Reader {
  public:
    explicit Reader(std::string source) : source_(std::move(source)) {}
    const std::string& source() const { return source_; }
    const std::string& error() const { return error_; }

    void warn(const std::string& field, const std::string& what);
    // Sets the error (the first one is kept) and returns false.
    bool fail(const std::string& field, const std::string& what);
    // An unknown key (the field, e.g. "params.fooBar"): all of a file's make one warning.
    void unknown(const std::string& field);
    // The warnings: the unknown keys' first, then the others in file order, at most kMaxPresetWarnings,
    // then "<file>: ... and K more warnings".
    std::vector<std::string> takeWarnings();

  private:
    std::string line(const std::string& field, const std::string& what) const;
    std::string source_, error_;
    std::vector<std::string> warnings_, unknownNames_;
    size_t moreWarnings_ = 0, unknownCount_ = 0;
};

// "<parent>.<key>" with the key as a bounded, one-line excerpt (the key alone when `parent` is empty).
std::string fieldName(const std::string& parent, std::string_view key);
// "'<text>'", cut at kMaxQuoteChars.
std::string quotedText(std::string_view text);
// 99997 -> "99,997".
std::string countText(size_t n);

// Why a file of `bytes` bytes is not read, or nullopt: "the file is 5.2 MB; <what> is at most 1 MB".
std::optional<std::string> sizeProblem(uint64_t bytes, const char* what = "a preset");
// Reads a preset or quality file: regular files only, at most kMaxPresetFileBytes. The problem ("<path>:
// ...") or nullopt.
std::optional<std::string> readPresetText(const std::string& path, std::string& text,
                                          const char* what = "a preset");
// Parses `text` (at most kMaxPresetFileBytes, nested at most kMaxPresetNesting deep) keeping the order of
// keys; a repeated key keeps its first place and its last value. The problem, in plain words and without
// the file's name ("not valid JSON at line 3, column 7: ..."), or nullopt.
std::optional<std::string> parseOrderedJson(const std::string& text, ojson& out);
// The checks of parseOrderedJson (size, syntax, nesting) without building anything.
std::optional<std::string> checkJson(const std::string& text);
// parseOrderedJson, then the top level must be an object; false with the reader's error set.
bool parseRoot(Reader& r, const std::string& text, ojson& root);

// "a string", "a number", "an array", ... (style/param_json.h's names).
std::string typeName(const ojson& j);

// Common top-level fields: version, name (defaults to the file stem), description.
bool readHeader(Reader& r, const ojson& root, std::string& name, std::string& description);
// The value of the required string field `key`; nullopt after a refusal.
std::optional<std::string> requiredString(Reader& r, const ojson& root, const char* key,
                                          const std::string& expected);
// Reads one declared value into `values`; false (with the error set) for a wrong type.
bool readParam(Reader& r, const std::string& field, const ParamDecl& decl, const ojson& j,
               ParamValues& values);
// A NoiseFX: {enabled, space, scale, intensity, shift}, declared by noiseParams().
bool readNoiseChannel(Reader& r, const std::string& field, const ojson& j, NoiseFx& out);
ojson noiseToJson(const NoiseFx& n);

// A file the preset names (a paper, a texture), through io/files.h's confinePath: resolved against the
// preset's folder and used only inside it (or a trusted folder). Refused paths warn "<file>: <field>:
// <why>; <consequence>" and give nullopt.
std::optional<std::string> presetFilePath(Reader& r, const std::string& field, const std::string& written,
                                          const std::string& baseDir, const std::string& consequence);
// The file a saved preset at `presetPath` names for `file`: `file` itself when the preset's folder may name
// it, else a copy written beside the preset as "<preset stem>-<slot><extension>" (so that the saved preset
// loads again). A file that cannot be read is named as it is (loading warns about it).
std::string fileForSave(const std::string& file, const std::string& presetPath, const std::string& slot);
// The folder a saved preset's paths are written relative to: the resolved folder of `presetPath`.
std::string presetBaseDir(const std::string& presetPath);

// JSON -> ordered JSON for the small values paramToJson produces (scalars and arrays of numbers).
ojson ordered(const json& j);
// The fields every preset file starts with.
ojson presetHeader(const std::string& name, const std::string& description);
std::string lower(std::string s);

// What parsing a preset of type T returns on a refusal: the reader's error, no warnings.
template <class T> PresetLoad<T> refusal(const Reader& r) {
    PresetLoad<T> out;
    out.error = r.error();
    return out;
}

// Reads `path` (readPresetText) and parses it with `parse` (a read problem is the refusal).
template <class T>
PresetLoad<T> loadPresetFile(const std::string& path,
                             PresetLoad<T> (*parse)(const std::string&, const std::string&,
                                                    const std::string&)) {
    std::string text;
    if (auto problem = readPresetText(path, text)) {
        PresetLoad<T> out;
        out.error = *problem;
        return out;
    }
    return parse(text, path, absoluteDir(path));
}

} // namespace easel::presetio
