// `easel bench`: the JSON it prints. The style's frames and the framework's are timed in turn by two
// renderers, so both report every pass, and the ratios are the quotients of the totals they print.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

// Runs `easel bench ARGS` and parses its standard output (fails the test on a non-zero exit).
nlohmann::json bench(const std::string& args) {
    const fs::path out =
        fs::temp_directory_path() / ("easel_cli_bench_" + std::to_string(::getpid()) + ".json");
    const std::string cmd = std::string(EASEL_BINARY_DIR) + "/app/easel bench " + args + " > " + out.string();
    const int rc = std::system(cmd.c_str());
    EXPECT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) == 0) << cmd;
    std::ifstream in(out);
    nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    fs::remove(out);
    EXPECT_FALSE(j.is_discarded()) << cmd << ": not JSON";
    return j;
}

std::set<std::string> passNames(const nlohmann::json& passes) {
    std::set<std::string> names;
    for (const auto& p : passes) names.insert(p.at("name").get<std::string>());
    return names;
}

// The total of the passes that ran; the full-screen total leaves the scene pass out.
double total(const nlohmann::json& passes, bool fullscreen) {
    double sum = 0.0;
    for (const auto& p : passes) {
        const double ms = p.at("gpuMs").get<double>();
        EXPECT_TRUE(std::isfinite(ms) && ms >= 0.0) << p.dump();
        if (!p.at("enabled").get<bool>() || p.at("skipped").get<bool>()) continue;
        if (fullscreen && p.at("name") == "scene") continue;
        sum += ms;
    }
    return sum;
}

} // namespace

TEST(CliBench, StyleAndFrameworkAreBothTimedAndTheRatiosAreTheirQuotients) {
    const nlohmann::json j = bench("--size 96x54 --style oil --frames 2");
    ASSERT_TRUE(j.is_object());
    EXPECT_EQ(j.at("style"), "oil");
    ASSERT_TRUE(j.contains("framework"));
    const auto& fw = j.at("framework");
    const std::set<std::string> own = passNames(j.at("passes")), base = passNames(fw.at("passes"));
    EXPECT_TRUE(own.count("flowSmoothing") && own.count("impastoLighting"));
    EXPECT_TRUE(base.count("scene") && base.count("antiAliasing") && base.count("substrateLighting"));
    EXPECT_FALSE(base.count("flowSmoothing")) << "the framework's renderer drew the style";
    EXPECT_NEAR(j.at("fullscreenMsTotal").get<double>(), total(j.at("passes"), true), 1e-6);
    EXPECT_NEAR(fw.at("fullscreenMsTotal").get<double>(), total(fw.at("passes"), true), 1e-6);
    EXPECT_NEAR(fw.at("gpuMsTotal").get<double>(), total(fw.at("passes"), false), 1e-6);
    const double fs = fw.at("fullscreenMsTotal").get<double>(), all = fw.at("gpuMsTotal").get<double>();
    ASSERT_GT(fs, 0.0);
    ASSERT_GT(all, 0.0);
    EXPECT_NEAR(j.at("ratioFullscreen").get<double>(), j.at("fullscreenMsTotal").get<double>() / fs, 1e-9);
    EXPECT_NEAR(j.at("ratioWholeFrame").get<double>(), j.at("gpuMsTotal").get<double>() / all, 1e-9);
    // The style's passes cost something on top of the framework's (oil has a dozen full-screen passes).
    EXPECT_GT(j.at("ratioFullscreen").get<double>(), 1.0);
}

TEST(CliBench, TheFrameworkAloneHasNothingToCompareWith) {
    const nlohmann::json j = bench("--size 64x36 --style framework --frames 1");
    ASSERT_TRUE(j.is_object());
    EXPECT_FALSE(j.contains("framework"));
    EXPECT_FALSE(j.contains("ratioFullscreen"));
    EXPECT_GT(j.at("fullscreenMsTotal").get<double>(), 0.0);
}
