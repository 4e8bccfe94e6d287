#include "io/preset/preset_json.h"

#include "io/preset/preset_limits.h"
#include "scene/message.h"
#include "style/material_decl.h"
#include "style/param_json.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <unordered_map>

namespace easel::presetio {
namespace fs = std::filesystem;

// ---- messages ---------------------------------------------------------------------------------------

std::string Reader::line(const std::string& field, const std::string& what) const {
    return boundedLine(source_ + ": " + (field.empty() ? "" : field + ": ") + what);
}

void Reader::warn(const std::string& field, const std::string& what) {
    if (warnings_.size() < kMaxPresetWarnings)
        warnings_.push_back(line(field, what));
    else
        ++moreWarnings_;
}

bool Reader::fail(const std::string& field, const std::string& what) {
    if (error_.empty()) error_ = line(field, what);
    return false;
}

void Reader::unknown(const std::string& field) {
    if (unknownNames_.size() < kMaxListedUnknownKeys) unknownNames_.push_back(field);
    ++unknownCount_;
}

std::vector<std::string> Reader::takeWarnings() {
    std::vector<std::string> out;
    size_t more = moreWarnings_;
    if (unknownCount_ > 0) {
        std::string names;
        for (const auto& n : unknownNames_) names += (names.empty() ? "" : ", ") + n;
        if (unknownCount_ > unknownNames_.size())
            names += " and " + countText(unknownCount_ - unknownNames_.size()) + " more";
        out.push_back(line("", std::string(unknownCount_ == 1 ? "unknown key" : "unknown keys") +
                                   " ignored: " + names));
    }
    for (auto& w : warnings_) {
        if (out.size() < kMaxPresetWarnings)
            out.push_back(std::move(w));
        else
            ++more;
    }
    if (more > 0)
        out.push_back(
            line("", "... and " + countText(more) + (more == 1 ? " more warning" : " more warnings")));
    warnings_.clear();
    unknownNames_.clear();
    moreWarnings_ = unknownCount_ = 0;
    return out;
}

std::string fieldName(const std::string& parent, std::string_view key) {
    const std::string k = quoteExcerpt(key);
    return parent.empty() ? k : parent + "." + k;
}

std::string quotedText(std::string_view text) {
    return "'" + quoteExcerpt(text) + "'";
}

std::string countText(size_t n) {
    std::string digits = std::to_string(n), out;
    for (size_t i = 0; i < digits.size(); ++i) {
        if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
        out += digits[i];
    }
    return out;
}

// ---- reading ----------------------------------------------------------------------------------------

std::optional<std::string> sizeProblem(uint64_t bytes, const char* what) {
    if (bytes <= kMaxPresetFileBytes) return std::nullopt;
    auto mb = [](uint64_t b) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.1f", static_cast<double>(b) / 1e6);
        std::string s = buf;
        if (s.size() > 2 && s.compare(s.size() - 2, 2, ".0") == 0) s.resize(s.size() - 2);
        return s + " MB";
    };
    // Near the limit, megabytes with one decimal would read "1 MB; ... at most 1 MB": bytes then.
    if (bytes < kMaxPresetFileBytes + kMaxPresetFileBytes / 20)
        return "the file is " + countText(bytes) + " bytes; " + what + " is at most " +
               countText(kMaxPresetFileBytes) + " bytes";
    return "the file is " + mb(bytes) + "; " + what + " is at most " + mb(kMaxPresetFileBytes);
}

std::optional<std::string> readPresetText(const std::string& path, std::string& text, const char* what) {
    try {
        requireRegularFile(path);
        std::error_code ec;
        const uintmax_t size = fs::file_size(path, ec);
        if (ec) return boundedLine(path + ": cannot read the file size");
        if (auto problem = sizeProblem(size, what)) return boundedLine(path + ": " + *problem);
        text = readFileText(path, kMaxPresetFileBytes);
    } catch (const std::exception& e) {
        return boundedLine(e.what());
    }
    return std::nullopt;
}

namespace {

// A DOM builder for nlohmann's SAX parser that appends each key to its object in constant time
// (ordered_json's own parser searches the keys before it: quadratic) and stops at kMaxPresetNesting levels.
// Values are built bottom up: each open array or object is a frame that is moved into its parent when it
// closes.
class OrderedBuilder final : public nlohmann::json_sax<ojson> {
  public:
    // `build` false: only checks the syntax and the nesting (quality files are read by
    // parseQualityLevels).
    OrderedBuilder(const std::string& text, bool build) : text_(text), build_(build) {}
    ojson root;
    std::string problem;

    bool null() override { return put(ojson(nullptr)); }
    bool boolean(bool v) override { return put(ojson(v)); }
    bool number_integer(number_integer_t v) override { return put(ojson(v)); }
    bool number_unsigned(number_unsigned_t v) override { return put(ojson(v)); }
    bool number_float(number_float_t v, const string_t&) override { return put(ojson(v)); }
    bool string(string_t& v) override { return put(ojson(std::move(v))); }
    bool binary(binary_t&) override { return put(ojson(nullptr)); } // JSON text has none
    bool start_object(std::size_t) override { return open(ojson::object()); }
    bool start_array(std::size_t) override { return open(ojson::array()); }
    bool key(string_t& k) override {
        stack_.back().key = std::move(k);
        return true;
    }
    bool end_object() override { return close(); }
    bool end_array() override { return close(); }

    bool parse_error(std::size_t position, const std::string& lastToken,
                     const nlohmann::detail::exception& ex) override {
        // nlohmann's message names the line and column itself only for syntax errors; counted here for all.
        // The position is the last character read; for a number that does not fit, where the number starts.
        if (ex.id == 406 && position >= lastToken.size()) position -= lastToken.size() - 1;
        size_t line = 1, column = 1;
        const size_t end = std::min(position > 0 ? position - 1 : 0, text_.size());
        for (size_t i = 0; i < end; ++i) {
            if (text_[i] == '\n') {
                ++line;
                column = 1;
            } else {
                ++column;
            }
        }
        const std::string where = "at line " + std::to_string(line) + ", column " + std::to_string(column);
        if (ex.id == 406) { // a number that does not fit a double (1e999)
            problem = "not valid JSON " + where + ": the number " + quotedText(lastToken) + " is too large";
            return false;
        }
        // "[json.exception.parse_error.101] parse error at line 1, column 5: syntax error while parsing
        // value - invalid literal; last read: '<token>'": the words after the position, with the token cut.
        std::string what = ex.what();
        if (size_t at = what.find(": ");
            what.rfind("[json.exception.parse_error", 0) == 0 && at != std::string::npos)
            what.erase(0, at + 2);
        else
            what = plainJsonMessage(what);
        const std::string read = "last read: '" + lastToken + "'";
        if (size_t at = what.find(read); at != std::string::npos && lastToken.size() > kMaxQuoteChars)
            what.replace(at, read.size(), "last read: " + quotedText(lastToken));
        problem = "not valid JSON " + where + ": " + boundedLine(what, kMaxMessageChars / 2);
        return false;
    }

  private:
    struct Frame {
        ojson value;
        std::string key;                               // the pending key of an object
        std::unordered_map<std::string, size_t> index; // an object's keys: their place
    };

    bool open(ojson value) {
        if (stack_.size() >= static_cast<size_t>(kMaxPresetNesting)) {
            problem = "values nested deeper than " + std::to_string(kMaxPresetNesting) + " levels";
            return false;
        }
        stack_.push_back(Frame{std::move(value), {}, {}});
        return true;
    }

    bool close() {
        ojson value = std::move(stack_.back().value);
        stack_.pop_back();
        return put(std::move(value));
    }

    bool put(ojson&& v) {
        if (!build_) return true;
        if (stack_.empty()) {
            root = std::move(v);
            return true;
        }
        Frame& f = stack_.back();
        if (f.value.is_array()) {
            f.value.get_ref<ojson::array_t&>().push_back(std::move(v));
            return true;
        }
        // ordered_map is a std::vector of pairs: appended directly, found through the frame's index.
        auto& members = static_cast<ojson::object_t::Container&>(f.value.get_ref<ojson::object_t&>());
        auto [it, inserted] = f.index.try_emplace(f.key, members.size());
        if (inserted)
            members.emplace_back(std::move(f.key), std::move(v));
        else
            members[it->second].second = std::move(v);
        return true;
    }

    const std::string& text_;
    const bool build_;
    std::vector<Frame> stack_;
};

} // namespace

namespace {
std::optional<std::string> runParser(const std::string& text, OrderedBuilder& builder) {
    if (auto problem = sizeProblem(text.size())) return problem;
    try {
        if (!ojson::sax_parse(text, &builder))
            return builder.problem.empty() ? std::string("not valid JSON") : builder.problem;
    } catch (const std::exception& e) { // not expected: the SAX interface reports errors
        return "not valid JSON (" + plainJsonMessage(e.what()) + ")";
    }
    return std::nullopt;
}
} // namespace

std::optional<std::string> parseOrderedJson(const std::string& text, ojson& out) {
    OrderedBuilder builder(text, true);
    if (auto problem = runParser(text, builder)) return problem;
    out = std::move(builder.root);
    return std::nullopt;
}

std::optional<std::string> checkJson(const std::string& text) {
    OrderedBuilder checker(text, false);
    return runParser(text, checker);
}

bool parseRoot(Reader& r, const std::string& text, ojson& root) {
    if (auto problem = parseOrderedJson(text, root)) return r.fail("", *problem);
    if (!root.is_object())
        return r.fail("", "expected a JSON object at the top level, found " + typeName(root));
    return true;
}

std::string typeName(const ojson& j) {
    return jsonTypeName(json(j.type())); // an empty value of the same type: no copy of a large one
}

namespace {
// The value for paramFromJson: scalars and small arrays as they are; anything larger (which no declared
// type accepts) as an empty value of its type, so a 500,000-element array costs nothing to refuse.
json plainValue(const ojson& j) {
    switch (j.type()) {
    case json::value_t::boolean:
        return j.get<bool>();
    case json::value_t::number_integer:
        return j.get<std::int64_t>();
    case json::value_t::number_unsigned:
        return j.get<std::uint64_t>();
    case json::value_t::number_float:
        return j.get<double>();
    case json::value_t::string:
        return j.get<std::string>();
    case json::value_t::array: {
        json a = json::array();
        if (j.size() > 4) return a;
        for (const auto& e : j) a.push_back(e.is_array() || e.is_object() ? json(e.type()) : plainValue(e));
        return a;
    }
    default:
        return json(j.type());
    }
}
} // namespace

// ---- fields -----------------------------------------------------------------------------------------

namespace {
// A version as written: "3", or "1.84467e+19" for one that is not a small whole number.
std::string formatVersion(const ojson& v) {
    const double x = v.get<double>();
    if (x >= 0 && x < 1e9 && x == static_cast<double>(static_cast<long long>(x)))
        return std::to_string(static_cast<long long>(x));
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", x);
    return buf;
}
} // namespace

bool readHeader(Reader& r, const ojson& root, std::string& name, std::string& description) {
    if (auto it = root.find("version"); it != root.end()) {
        if (!it->is_number()) return r.fail("version", "expected a number, found " + typeName(*it));
        if (it->get<double>() > kFormatVersion)
            r.warn("version", "written by a newer Easel (version " + formatVersion(*it) +
                                  "); unknown fields are ignored");
    }
    name = fs::path(r.source()).stem().string();
    if (auto it = root.find("name"); it != root.end()) {
        if (!it->is_string()) return r.fail("name", "expected a string, found " + typeName(*it));
        name = it->get<std::string>();
    }
    if (auto it = root.find("description"); it != root.end()) {
        if (!it->is_string()) return r.fail("description", "expected a string, found " + typeName(*it));
        description = it->get<std::string>();
    }
    return true;
}

std::optional<std::string> requiredString(Reader& r, const ojson& root, const char* key,
                                          const std::string& expected) {
    auto it = root.find(key);
    if (it == root.end()) {
        r.fail(key, "missing; expected " + expected);
        return std::nullopt;
    }
    if (!it->is_string()) {
        r.fail(key, "expected a string, found " + typeName(*it));
        return std::nullopt;
    }
    return it->get<std::string>();
}

bool readParam(Reader& r, const std::string& field, const ParamDecl& decl, const ojson& j,
               ParamValues& values) {
    ParamReadResult res = paramFromJson(decl, plainValue(j));
    if (res.error) return r.fail(field, *res.error);
    if (res.warning) r.warn(field, *res.warning);
    values[decl.name] = res.value;
    return true;
}

bool readNoiseChannel(Reader& r, const std::string& field, const ojson& j, NoiseFx& out) {
    if (!j.is_object())
        return r.fail(field,
                      "expected an object {enabled, space, scale, intensity, shift}, found " + typeName(j));
    ParamValues v;
    for (const auto& [key, value] : j.items()) {
        const ParamDecl* decl = noiseParams().find(key);
        if (!decl) {
            r.unknown(fieldName(field, key));
            continue;
        }
        if (!readParam(r, field + "." + key, *decl, value, v)) return false;
    }
    const ParamSet& p = noiseParams();
    out.enabled = paramBool(v, *p.find("enabled"));
    parseNoiseSpace(paramEnum(v, *p.find("space")), out.space);
    out.scale = static_cast<float>(paramNumber(v, *p.find("scale")));
    out.intensity = static_cast<float>(paramNumber(v, *p.find("intensity")));
    out.shift = static_cast<float>(paramNumber(v, *p.find("shift")));
    return true;
}

ojson noiseToJson(const NoiseFx& n) {
    ojson o = ojson::object();
    o["enabled"] = n.enabled;
    o["space"] = noiseSpaceName(n.space);
    o["scale"] = static_cast<double>(n.scale);
    o["intensity"] = static_cast<double>(n.intensity);
    o["shift"] = static_cast<double>(n.shift);
    return o;
}

// ---- files a preset names ---------------------------------------------------------------------------

std::optional<std::string> presetFilePath(Reader& r, const std::string& field, const std::string& written,
                                          const std::string& baseDir, const std::string& consequence) {
    const ConfinedPath c = confinePath(written, baseDir, "the preset's folder");
    if (!c.ok()) {
        r.warn(field, c.reason + "; " + consequence);
        return std::nullopt;
    }
    return c.path;
}

std::string presetBaseDir(const std::string& presetPath) {
    std::error_code ec;
    const fs::path dir = fs::weakly_canonical(fs::path(absoluteDir(presetPath)), ec);
    return ec || dir.empty() ? absoluteDir(presetPath) : dir.string();
}

std::string fileForSave(const std::string& file, const std::string& presetPath, const std::string& slot) {
    const std::string base = presetBaseDir(presetPath);
    const ConfinedPath c = confinePath(file, base, "the preset's folder");
    if (c.ok()) return c.path;
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) return file; // nothing to copy: loading warns about it
    std::string ext = fs::path(file).extension().string();
    if (ext.empty()) ext = ".png";
    const std::string copy =
        (fs::path(base) / (fs::path(presetPath).stem().string() + "-" + slot + ext)).string();
    writeBytesFileAtomically(copy, readFileBytes(file));
    return copy;
}

// ---- writing ----------------------------------------------------------------------------------------

ojson ordered(const json& j) {
    if (j.is_array()) {
        ojson a = ojson::array();
        for (const auto& e : j) a.push_back(ordered(e));
        return a;
    }
    if (j.is_boolean()) return j.get<bool>();
    if (j.is_number_integer()) return j.get<long long>();
    if (j.is_number()) return j.get<double>();
    if (j.is_string()) return j.get<std::string>();
    return nullptr;
}

ojson presetHeader(const std::string& name, const std::string& description) {
    ojson root = ojson::object();
    root["version"] = kFormatVersion;
    root["name"] = name;
    if (!description.empty()) root["description"] = description;
    return root;
}

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

} // namespace easel::presetio
