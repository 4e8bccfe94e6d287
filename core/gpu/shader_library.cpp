#include "gpu/shader_library.h"

#include <algorithm>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace easel::gpu {
namespace fs = std::filesystem;

namespace {

std::string readText(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    if (!in) throw std::runtime_error(p.string() + ": cannot open shader file");
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::string variantKey(const std::string& vs, const std::string& fs_,
                       const std::vector<std::string>& defines) {
    std::string k = vs + "|" + fs_;
    for (const auto& d : defines) k += "|" + d;
    return k;
}

// Replaces GLSL source-string numbers ("3:17(2): error" on Mesa, "3(17) : error" on NVIDIA) by file names.
std::string translateLog(const std::string& log, const std::vector<std::string>& files) {
    static const std::regex mesa(R"((\d+):(\d+)\((\d+)\))");
    static const std::regex nvidia(R"((\d+)\((\d+)\) :)");
    std::string out;
    std::istringstream lines(log);
    std::string line;
    while (std::getline(lines, line)) {
        std::smatch m;
        if (std::regex_search(line, m, mesa)) {
            size_t idx = std::stoul(m[1].str());
            if (idx < files.size())
                line = m.prefix().str() + files[idx] + ":" + m[2].str() + ":" + m[3].str() + m.suffix().str();
        } else if (std::regex_search(line, m, nvidia)) {
            size_t idx = std::stoul(m[1].str());
            if (idx < files.size())
                line = m.prefix().str() + files[idx] + ":" + m[2].str() + ":" + m.suffix().str();
        }
        out += line + "\n";
    }
    return out;
}

GLuint compileStage(GLenum stage, const std::string& source, std::string& log) {
    GLuint s = glCreateShader(stage);
    const char* src = source.c_str();
    glShaderSource(s, 1, &src, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        GLint len = 0;
        glGetShaderiv(s, GL_INFO_LOG_LENGTH, &len);
        std::string l(static_cast<size_t>(std::max(len, 1)), '\0');
        glGetShaderInfoLog(s, len, nullptr, l.data());
        log += l.c_str();
        glDeleteShader(s);
        return 0;
    }
    return s;
}

} // namespace

ShaderLibrary::ShaderLibrary(fs::path root) : root_(std::move(root)) {}

void ShaderLibrary::expandInto(const std::string& file, std::vector<std::string>& files, std::string& out,
                               int depth) const {
    if (depth > 16) throw std::runtime_error(file + ": #include nested too deeply (recursive include?)");
    int index = static_cast<int>(files.size());
    files.push_back(file);
    std::string text = readText(root_ / file);
    out += "#line 1 " + std::to_string(index) + "\n";
    std::istringstream lines(text);
    std::string line;
    int lineNo = 0;
    static const std::regex include(R"(^\s*#\s*include\s+\"([^\"]+)\")");
    while (std::getline(lines, line)) {
        ++lineNo;
        std::smatch m;
        if (std::regex_search(line, m, include)) {
            fs::path inc = fs::path(file).parent_path() / m[1].str();
            if (!fs::exists(root_ / inc)) inc = fs::path(m[1].str()); // fall back to the shader root
            if (!fs::exists(root_ / inc))
                throw std::runtime_error(file + ":" + std::to_string(lineNo) + ": included file '" +
                                         m[1].str() + "' not found");
            expandInto(inc.generic_string(), files, out, depth + 1);
            out += "#line " + std::to_string(lineNo + 1) + " " + std::to_string(index) + "\n";
        } else {
            out += line + "\n";
        }
    }
}

std::string ShaderLibrary::expand(const std::string& file, const std::vector<std::string>& defines,
                                  std::vector<std::string>& files, std::string stageDefine) const {
    std::string out = "#version 450 core\n#define " + stageDefine + " 1\n";
    for (const auto& d : defines) {
        auto eq = d.find('=');
        out += "#define " + (eq == std::string::npos ? d : d.substr(0, eq) + " " + d.substr(eq + 1)) + "\n";
    }
    expandInto(file, files, out, 0);
    return out;
}

fs::file_time_type ShaderLibrary::newestStamp(const std::vector<std::string>& files) const {
    auto newest = fs::file_time_type::min(); // the clock's epoch is not 1970: times can be negative
    for (const auto& f : files) {
        std::error_code ec;
        auto t = fs::last_write_time(root_ / f, ec);
        if (!ec && t > newest) newest = t;
    }
    return newest;
}

bool ShaderLibrary::build(Variant& v) {
    std::string name = v.fragment;
    for (const auto& d : v.defines) name += " " + d;
    std::vector<std::string> vfiles, ffiles;
    std::string log;
    GLuint vs = 0, fsh = 0;
    std::vector<std::string> all;
    try {
        std::string vsrc = expand(v.vertex, v.defines, vfiles, "VERTEX_SHADER");
        std::string fsrc = expand(v.fragment, v.defines, ffiles, "FRAGMENT_SHADER");
        all = vfiles;
        all.insert(all.end(), ffiles.begin(), ffiles.end());
        v.files = all;
        v.stamp = newestStamp(all);
        std::string vlog, flog;
        vs = compileStage(GL_VERTEX_SHADER, vsrc, vlog);
        fsh = compileStage(GL_FRAGMENT_SHADER, fsrc, flog);
        if (!vlog.empty()) log += translateLog(vlog, vfiles);
        if (!flog.empty()) log += translateLog(flog, ffiles);
    } catch (const std::exception& e) {
        log = e.what();
        // The files read up to the failure (the one with the missing include among them): the variant is
        // built again when one of them changes, not on every reload check.
        all = vfiles;
        all.insert(all.end(), ffiles.begin(), ffiles.end());
        v.files = all;
        v.stamp = newestStamp(all);
    }
    if (vs && fsh) {
        GLuint p = glCreateProgram();
        glAttachShader(p, vs);
        glAttachShader(p, fsh);
        glLinkProgram(p);
        GLint ok = 0;
        glGetProgramiv(p, GL_LINK_STATUS, &ok);
        if (ok) {
            v.program = Program(p);
            ++compiles_;
        } else {
            GLint len = 0;
            glGetProgramiv(p, GL_INFO_LOG_LENGTH, &len);
            std::string l(static_cast<size_t>(std::max(len, 1)), '\0');
            glGetProgramInfoLog(p, len, nullptr, l.data());
            log += "link: " + std::string(l.c_str());
            glDeleteProgram(p);
        }
    }
    if (vs) glDeleteShader(vs);
    if (fsh) glDeleteShader(fsh);
    // Replace this variant's previous diagnostic (if any) with the new outcome.
    std::erase_if(diagnostics_, [&](const ShaderDiagnostic& d) { return d.variant == name; });
    bool ok = log.empty() && v.program;
    if (!ok) diagnostics_.push_back({name, log.empty() ? "unknown failure" : log});
    return ok;
}

const Program* ShaderLibrary::program(const std::string& vertex, const std::string& fragment,
                                      const std::vector<std::string>& defines) {
    std::string key = variantKey(vertex, fragment, defines);
    auto it = variants_.find(key);
    if (it == variants_.end()) {
        auto v = std::make_unique<Variant>();
        v->vertex = vertex;
        v->fragment = fragment;
        v->defines = defines;
        build(*v);
        it = variants_.emplace(key, std::move(v)).first;
    }
    return it->second->program ? &it->second->program : nullptr;
}

const std::vector<std::string>& ShaderLibrary::bakeableUniforms(const std::string& fragment) {
    auto it = bakeable_.find(fragment);
    if (it != bakeable_.end()) return it->second;
    std::vector<std::string> names;
    try {
        std::vector<std::string> files;
        const std::string src = expand(fragment, {}, files, "FRAGMENT_SHADER");
        static const std::regex baked(R"(\bBAKED_(u_[A-Za-z0-9_]+))");
        for (auto m = std::sregex_iterator(src.begin(), src.end(), baked); m != std::sregex_iterator(); ++m)
            names.push_back((*m)[1].str());
    } catch (const std::runtime_error&) {
        // A missing file: the program request reports it; nothing is baked.
    }
    std::sort(names.begin(), names.end());
    names.erase(std::unique(names.begin(), names.end()), names.end());
    return bakeable_.emplace(fragment, std::move(names)).first->second;
}

int ShaderLibrary::reloadChanged() {
    int n = 0;
    for (auto& [key, v] : variants_) {
        if (newestStamp(v->files) == v->stamp) continue;
        bakeable_.clear(); // an edited file may guard other uniforms now
        // A failed build leaves v->program as it was: the last good program keeps running.
        build(*v);
        ++n;
    }
    return n;
}

size_t ShaderLibrary::variantCount() const {
    return static_cast<size_t>(std::count_if(variants_.begin(), variants_.end(),
                                             [](const auto& kv) { return bool(kv.second->program); }));
}

int ShaderLibrary::reloadAll() {
    bakeable_.clear();
    int n = 0;
    for (auto& [key, v] : variants_)
        if (build(*v)) ++n;
    return n;
}

std::vector<std::string> ShaderLibrary::variantNames() const {
    std::vector<std::string> names;
    for (const auto& [key, v] : variants_) {
        if (!v->program) continue; // never compiled: only in diagnostics()
        std::string n = v->fragment;
        for (const auto& d : v->defines) n += " " + d;
        names.push_back(n);
    }
    return names;
}

} // namespace easel::gpu
