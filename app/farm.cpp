#include "farm.h"

#include "delivery.h"
#include "io/atomic_file.h"
#include "scene_source.h"
#include "sequence.h"
#include "shot.h"

#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace easel::app {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kManifest = "easel_farm.json";

std::string quote(const std::string& s) {
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

std::string selfExecutable() {
    std::error_code ec;
    fs::path p = fs::read_symlink("/proc/self/exe", ec);
    if (ec) throw std::runtime_error("farm: cannot find the easel executable (/proc/self/exe)");
    return p.string();
}

// Runs a command line through the shell; returns its exit status and standard output.
int capture(const std::string& command, std::string& out) {
    out.clear();
    FILE* p = popen(command.c_str(), "r");
    if (!p) return 127;
    char buf[4096];
    size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
    int rc = pclose(p);
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : 128;
}

std::string trimmed(std::string s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
    size_t b = s.find_first_not_of(" \n");
    return b == std::string::npos ? "" : s.substr(b);
}

void writeText(const std::string& path, const std::string& text) {
    writeFileAtomically(path, [&](const std::string& temp) {
        std::ofstream out(temp, std::ios::binary | std::ios::trunc);
        if (!out) throw std::runtime_error(path + ": cannot create the file");
        out << text;
        out.flush();
        if (!out) throw std::runtime_error(path + ": write failed (disk full?)");
    });
}

json readManifest(const std::string& dir) {
    const std::string path = (fs::path(dir) / kManifest).string();
    std::ifstream in(path);
    if (!in)
        throw std::runtime_error(
            path + ": no farm manifest here (run `easel farm submit` first, or give its --job-dir)");
    json m;
    try {
        m = json::parse(in);
    } catch (const json::exception& e) {
        throw std::runtime_error(path + ": not a farm manifest (" + std::string(e.what()) + ")");
    }
    for (const char* key :
         {"scene", "output", "frames", "step", "chunk", "sizes", "renderArgs", "jobs", "easel"})
        if (!m.contains(key)) throw std::runtime_error(path + ": field '" + key + "' is missing");
    return m;
}

// Writes the job script for `chunks` and submits it; returns the job id.
std::string submitArray(const json& m, const std::string& dir, const std::vector<std::string>& chunks,
                        const std::string& tag) {
    const std::string script = (fs::path(dir) / ("easel_farm_" + tag + ".sh")).string();
    std::ostringstream s;
    s << "#!/bin/bash\n"
      << "# Written by `easel farm submit`: one array task per chunk of frames.\n"
      << "#SBATCH --job-name=" << m.value("name", std::string("easel")) << "\n"
      << "#SBATCH --array=0-" << chunks.size() - 1 << "\n"
      << "#SBATCH --output=" << (fs::path(dir) / ("easel_farm_" + tag + "_%A_%a.log")).string() << "\n"
      << "#SBATCH --chdir=" << m["cwd"].get<std::string>() << "\n"
      << "#SBATCH --ntasks=1\n"
      << "CHUNKS=(";
    for (size_t i = 0; i < chunks.size(); ++i) s << (i ? " " : "") << chunks[i];
    s << ")\n"
      << "exec " << quote(m["easel"].get<std::string>()) << " render";
    if (!m["scene"].get<std::string>().empty()) s << " " << quote(m["scene"].get<std::string>());
    s << " --frames \"${CHUNKS[$SLURM_ARRAY_TASK_ID]}\" --output " << quote(m["output"].get<std::string>())
      << " --resume --progress lines";
    for (const auto& a : m["renderArgs"]) s << " " << quote(a.get<std::string>());
    s << "\n";
    writeText(script, s.str());
    fs::permissions(script, fs::perms::owner_all | fs::perms::group_read | fs::perms::others_read);

    std::string cmd = "sbatch --parsable";
    if (m.contains("partition") && !m["partition"].get<std::string>().empty())
        cmd += " --partition=" + quote(m["partition"].get<std::string>());
    for (const auto& a : m.value("sbatchArgs", json::array())) cmd += " " + quote(a.get<std::string>());
    cmd += " " + quote(script) + " 2>&1";
    std::string out;
    int rc = capture(cmd, out);
    out = trimmed(out);
    if (rc != 0)
        throw std::runtime_error("farm: sbatch failed (exit " + std::to_string(rc) + "): " +
                                 (out.empty() ? "no output (is Slurm installed and SLURM_CONF set?)" : out));
    std::string id = out.substr(0, out.find(';')); // --parsable: "ID" or "ID;CLUSTER"
    if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
        throw std::runtime_error("farm: sbatch printed no job id ('" + out + "')");
    return id;
}

std::vector<int> framesOf(const json& m) {
    return m["frames"].get<std::vector<int>>();
}

std::vector<std::pair<int, int>> sizesOf(const json& m) {
    return m["sizes"].get<std::vector<std::pair<int, int>>>();
}

// Frames not on disk, incomplete, or of another render than this job's (fingerprint, app/delivery.h).
std::vector<int> missingFrames(const json& m) {
    std::vector<int> missing;
    const auto sizes = sizesOf(m);
    const std::string pattern = m["output"].get<std::string>();
    const std::string fingerprint = m.value("fingerprint", std::string());
    for (int f : framesOf(m)) {
        const std::string path = framePath(pattern, f);
        if (!frameFileValid(path, sizes) || (!fingerprint.empty() && fileFingerprint(path) != fingerprint))
            missing.push_back(f);
    }
    return missing;
}

// An array task that ended without completing, as Slurm's controller remembers it (MinJobAge).
struct EndedTask {
    std::string id, state, exitCode, log;
};

// Fields of `scontrol show job --oneliner` records ("Key=Value" separated by spaces).
std::string field(const std::string& line, const std::string& key) {
    size_t at = 0;
    while ((at = line.find(key + "=", at)) != std::string::npos) {
        if (at == 0 || line[at - 1] == ' ') {
            const size_t from = at + key.size() + 1;
            return line.substr(from, line.find(' ', from) - from);
        }
        at += key.size();
    }
    return {};
}

// Slurm's ArrayTaskId: "3", "0,2", "0-4", "1-7%2" (at most 2 at once) or a mix.
std::set<int> taskIds(std::string text) {
    std::set<int> ids;
    if (auto pct = text.find('%'); pct != std::string::npos) text = text.substr(0, pct);
    std::istringstream in(text);
    for (std::string item; std::getline(in, item, ',');) {
        const auto dash = item.find('-');
        char* end = nullptr;
        const long a = std::strtol(item.c_str(), &end, 10);
        if (end == item.c_str()) continue;
        const long b = dash == std::string::npos ? a : std::strtol(item.c_str() + dash + 1, nullptr, 10);
        for (long k = a; k <= b && k - a < 100000; ++k) ids.insert(static_cast<int>(k));
    }
    return ids;
}

// The manifest's tasks that failed, were cancelled, timed out or ran out of memory. A task cancelled before
// it started leaves no record in Slurm (without accounting): a task of a job Slurm still knows that no
// record mentions was cancelled then.
std::vector<EndedTask> endedTasks(const json& m) {
    std::vector<EndedTask> out;
    const json counts = m.value("taskCounts", json::object());
    for (const auto& j : m["jobs"]) {
        const std::string id = j.get<std::string>();
        std::string text;
        if (capture("scontrol show job --oneliner " + quote(id) + " 2>/dev/null", text) != 0)
            continue; // forgotten (older than MinJobAge): only the frames on disk tell
        std::set<int> seen;
        std::istringstream in(text);
        for (std::string line; std::getline(in, line);) {
            const std::string state = field(line, "JobState");
            const std::string array = field(line, "ArrayJobId"), task = field(line, "ArrayTaskId");
            const std::set<int> ids = taskIds(task);
            seen.insert(ids.begin(), ids.end());
            static const std::set<std::string> bad = {"FAILED",    "CANCELLED", "TIMEOUT",   "OUT_OF_MEMORY",
                                                      "NODE_FAIL", "PREEMPTED", "BOOT_FAIL", "DEADLINE"};
            if (!bad.count(state)) continue;
            EndedTask t;
            t.id = array.empty() ? field(line, "JobId") : array + "_" + task;
            t.state = state;
            t.exitCode = field(line, "ExitCode");
            t.log = field(line, "StdOut");
            out.push_back(t);
        }
        if (!counts.contains(id) || seen.empty()) continue;
        for (int k = 0; k < counts[id].get<int>(); ++k)
            if (!seen.count(k)) out.push_back({id + "_" + std::to_string(k), "CANCELLED", "", ""});
    }
    return out;
}

// "1:0" -> "exit 1"; "0:9" -> "killed by signal 9" (Slurm's ExitCode is status:signal); none: the task
// never started.
std::string describeExit(const std::string& code) {
    if (code.empty()) return "never started";
    const auto colon = code.find(':');
    if (colon == std::string::npos) return "exit code " + code;
    const std::string status = code.substr(0, colon), signal = code.substr(colon + 1);
    if (signal != "0" && !signal.empty()) return "killed by signal " + signal;
    return "exit " + status;
}

// Array tasks of the manifest's jobs that Slurm still knows (pending or running): "ID_TASK STATE" lines.
std::vector<std::string> activeTasks(const json& m, bool& ok) {
    std::string ids;
    for (const auto& j : m["jobs"]) ids += (ids.empty() ? "" : ",") + j.get<std::string>();
    std::vector<std::string> lines;
    ok = true;
    if (ids.empty()) return lines;
    std::string out;
    int rc = capture("squeue --noheader --array --format='%i %T' --jobs=" + ids + " 2>&1", out);
    if (rc != 0) {
        // squeue refuses ids it has already forgotten: finished jobs.
        if (out.find("Invalid job id") != std::string::npos) return lines;
        ok = false;
        lines.push_back(trimmed(out));
        return lines;
    }
    std::istringstream in(out);
    for (std::string line; std::getline(in, line);)
        if (!trimmed(line).empty()) lines.push_back(trimmed(line));
    return lines;
}

int submit(const Options& o) {
    const FrameRange range = parseFrameRange(o.frameSpec);
    const std::vector<int> frames = range.frames();
    if (frames.size() > 1 && !hasFramePattern(o.output))
        throw std::runtime_error(
            "--output: a sequence needs a frame-number pattern in the name, e.g. shot.####.png");
    // The scene is read here too: a broken scene or override fails now, not in every task.
    Scene scene = openScene(o.scene);
    applyOverrides(scene, o);
    selectAnimations(scene, o.animation);
    (void)resolveCameraNode(scene, o.camera);
    const fs::path output = fs::absolute(o.output);
    const std::string dir =
        o.jobDir.empty() ? output.parent_path().string() : fs::absolute(o.jobDir).string();
    std::error_code ec;
    fs::create_directories(dir, ec);
    fs::create_directories(output.parent_path(), ec);
    if (!fs::is_directory(dir)) throw std::runtime_error("--job-dir: cannot create '" + dir + "'");

    json m;
    m["name"] = "easel-" + (o.scene.empty() ? std::string("demo") : fs::path(o.scene).stem().string());
    m["scene"] = o.scene.empty() ? std::string() : fs::absolute(o.scene).string(); // "" = the demo
    m["output"] = output.string();
    m["frames"] = frames;
    m["step"] = range.step;
    m["chunk"] = o.chunk;
    m["sizes"] = frameSizes(o);
    // What each task's frames must record (the tasks render with the same options).
    m["fingerprint"] = renderFingerprint(o, scene.stylization.style);
    m["renderArgs"] = o.renderArgs;
    m["partition"] = o.partition;
    m["sbatchArgs"] = o.sbatchArgs;
    m["cwd"] = fs::current_path().string();
    m["easel"] = selfExecutable();
    m["jobs"] = json::array();
    const std::vector<std::string> chunks = chunkSpecs(frames, range.step, o.chunk);
    const std::string id = submitArray(m, dir, chunks, "submit");
    m["jobs"].push_back(id);
    m["taskCounts"][id] = chunks.size();
    writeText((fs::path(dir) / kManifest).string(), m.dump(2) + "\n");
    std::printf("submitted job %s: %zu frames in %zu array tasks of up to %d frames; job folder %s\n",
                id.c_str(), frames.size(), chunks.size(), o.chunk, dir.c_str());
    return 0;
}

int status(const Options& o) {
    const json m = readManifest(o.jobDir);
    bool ok = true;
    auto tasks = activeTasks(m, ok);
    const auto frames = framesOf(m);
    const auto missing = missingFrames(m);
    std::string jobs;
    for (const auto& j : m["jobs"]) jobs += (jobs.empty() ? "" : ", ") + j.get<std::string>();
    std::printf("jobs %s\n", jobs.c_str());
    if (!ok)
        std::printf("squeue failed: %s\n", tasks.empty() ? "" : tasks.front().c_str());
    else if (tasks.empty())
        std::printf("no task pending or running\n");
    else
        for (const auto& t : tasks) std::printf("task %s\n", t.c_str());
    const auto ended = endedTasks(m);
    for (const auto& t : ended)
        std::printf("task %s %s (%s), log %s\n", t.id.c_str(), t.state.c_str(),
                    describeExit(t.exitCode).c_str(), t.log.empty() ? "(none)" : t.log.c_str());
    if (!ended.empty())
        std::printf(
            "%zu task(s) failed or were cancelled: their frames are missing until `easel farm collect "
            "--resubmit`\n",
            ended.size());
    std::printf("frames valid on disk: %zu of %zu\n", frames.size() - missing.size(), frames.size());
    if (!missing.empty()) std::printf("missing: %s\n", describeFrames(missing).c_str());
    return ok ? 0 : 1;
}

int collect(const Options& o) {
    json m = readManifest(o.jobDir);
    const auto frames = framesOf(m);
    const auto missing = missingFrames(m);
    if (missing.empty()) {
        std::printf("all %zu frames are on disk and valid\n", frames.size());
        return 0;
    }
    std::printf("missing or invalid: %zu of %zu frames: %s\n", missing.size(), frames.size(),
                describeFrames(missing).c_str());
    if (!o.resubmit) return 3;
    bool ok = true;
    auto tasks = activeTasks(m, ok);
    if (!ok)
        throw std::runtime_error("farm collect: squeue failed, not resubmitting (" +
                                 (tasks.empty() ? std::string() : tasks.front()) + ")");
    if (!tasks.empty())
        throw std::runtime_error("farm collect: " + std::to_string(tasks.size()) +
                                 " task(s) still pending or running; wait for them (easel farm status) or "
                                 "cancel them (scancel) before --resubmit");
    const auto chunks = chunkSpecs(missing, m["step"].get<int>(), m["chunk"].get<int>());
    // Absolute, as submit writes it: Slurm resolves the scripts' log paths against the submit-time folder.
    const std::string id = submitArray(m, fs::absolute(o.jobDir).string(), chunks,
                                       "resubmit" + std::to_string(m["jobs"].size()));
    m["jobs"].push_back(id);
    m["taskCounts"][id] = chunks.size();
    writeText((fs::path(o.jobDir) / kManifest).string(), m.dump(2) + "\n");
    std::printf("resubmitted %zu frames as job %s (%zu array tasks)\n", missing.size(), id.c_str(),
                chunks.size());
    return 0;
}

} // namespace

std::vector<std::string> chunkSpecs(const std::vector<int>& frames, int step, int chunk) {
    std::vector<std::string> out;
    size_t i = 0;
    while (i < frames.size()) {
        size_t j = i;
        while (j + 1 < frames.size() && static_cast<int>(j + 1 - i) < chunk &&
               frames[j + 1] == frames[j] + step)
            ++j;
        std::string spec = std::to_string(frames[i]) + "-" + std::to_string(frames[j]);
        if (step != 1) spec += ":" + std::to_string(step);
        out.push_back(spec);
        i = j + 1;
    }
    return out;
}

std::string describeFrames(const std::vector<int>& frames) {
    std::string out;
    size_t i = 0;
    while (i < frames.size()) {
        size_t j = i;
        while (j + 1 < frames.size() && frames[j + 1] == frames[j] + 1) ++j;
        out += (out.empty() ? "" : ", ") + std::to_string(frames[i]);
        if (j > i) out += "-" + std::to_string(frames[j]);
        i = j + 1;
    }
    return out;
}

int runFarm(const Options& o) {
    if (o.farmAction == "submit") return submit(o);
    if (o.farmAction == "status") return status(o);
    if (o.farmAction == "collect") return collect(o);
    throw std::runtime_error("farm: expected submit, status or collect");
}

} // namespace easel::app
