#pragma once
// Shader files under shaders/: `#include "file"` of shared files, define sets turned into cached program
// variants (key = files + defines), hot reload when a file changes. A variant that fails to compile keeps
// its last good program and records the compiler log with file names and line numbers.
#include "gpu/program.h"

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace easel::gpu {

struct ShaderDiagnostic {
    std::string variant; // "framework/edge_detection.frag [DEFINE...]"
    std::string log;     // compiler/linker log, source numbers replaced by file names: "file.frag:12: ..."
};

class ShaderLibrary {
  public:
    explicit ShaderLibrary(std::filesystem::path root);
    const std::filesystem::path& root() const { return root_; }

    // The program for this vertex + fragment pair and define set, compiled on first request. Returns nullptr
    // if it has never compiled successfully (its diagnostic is then in diagnostics()).
    const Program* program(const std::string& vertex, const std::string& fragment,
                           const std::vector<std::string>& defines = {});

    // Recompiles every variant whose files (or included files) changed on disk. A failing variant keeps its
    // previous program (and its diagnostic is replaced). Returns the number of variants rebuilt, failed or
    // not: the frame needs rendering again only then.
    int reloadChanged();
    // Recompiles everything (the "reload" button).
    int reloadAll();

    // The uniforms a shader lets its user compile in as constants: every u_<name> for which the file (its
    // includes expanded) tests the macro BAKED_u_<name>, whose value then replaces the uniform, for
    // example
    //     #ifdef BAKED_u_paintStrokeLength
    //     const float u_paintStrokeLength = float(BAKED_u_paintStrokeLength);
    //     #else
    //     uniform float u_paintStrokeLength;
    //     #endif
    // A loop whose count follows from such a constant then has a fixed count, which the compiler unrolls
    // (on llvmpipe a loop of uniform count costs about as much per step as a texture fetch). Sorted, read
    // once per file; a reload reads the files again. Empty when the file cannot be read.
    const std::vector<std::string>& bakeableUniforms(const std::string& fragment);

    const std::vector<ShaderDiagnostic>& diagnostics() const { return diagnostics_; }
    // Variants that hold a program (a variant that never compiled is only in diagnostics()).
    size_t variantCount() const;
    size_t compileCount() const { return compiles_; } // successful compiles since start
    std::vector<std::string> variantNames() const;

    // Preprocessed source of a file with includes expanded and `#line` directives (for tests and tools).
    // Throws std::runtime_error naming the file when it or an include is missing or includes recurse.
    std::string expand(const std::string& file, const std::vector<std::string>& defines,
                       std::vector<std::string>& files, std::string stageDefine) const;

  private:
    struct Variant {
        std::string vertex, fragment;
        std::vector<std::string> defines;
        Program program;
        std::vector<std::string> files; // every file the variant read, for hot reload
        std::filesystem::file_time_type stamp{};
    };
    bool build(Variant& v);
    std::filesystem::file_time_type newestStamp(const std::vector<std::string>& files) const;
    void expandInto(const std::string& file, std::vector<std::string>& files, std::string& out,
                    int depth) const;

    std::filesystem::path root_;
    std::map<std::string, std::unique_ptr<Variant>> variants_;
    std::map<std::string, std::vector<std::string>> bakeable_; // fragment file -> bakeable uniforms
    std::vector<ShaderDiagnostic> diagnostics_;
    size_t compiles_ = 0;
};

} // namespace easel::gpu
