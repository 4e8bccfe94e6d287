#include "io/exr_file.h"

#include "io/atomic_file.h"

#include <Imath/half.h>
#include <ImfChannelList.h>
#include <ImfFloatAttribute.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfMatrixAttribute.h>
#include <ImfMultiPartOutputFile.h>
#include <ImfOutputPart.h>
#include <ImfPartType.h>
#include <ImfStandardAttributes.h>
#include <ImfStringAttribute.h>

#include <cmath>
#include <cstdio>
#include <numeric>
#include <stdexcept>

namespace easel {
namespace {

Imath::M44f toExr(const glm::mat4& m) {
    Imath::M44f out;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) out[r][c] = m[r][c]; // GLM column r = OpenEXR row r
    return out;
}

// fps as a rational: whole numbers exactly, NTSC rates as n * 1000 / 1001, others to 1/1000.
Imf::Rational rationalFps(double fps) {
    if (std::abs(fps - std::round(fps)) < 1e-9) return Imf::Rational(static_cast<int>(std::lround(fps)), 1);
    const double ntsc = fps * 1001.0 / 1000.0;
    if (std::abs(ntsc - std::round(ntsc)) < 1e-6)
        return Imf::Rational(static_cast<int>(std::lround(ntsc)) * 1000, 1001);
    const int n = static_cast<int>(std::lround(fps * 1000.0));
    const int g = std::gcd(n, 1000);
    return Imf::Rational(n / g, static_cast<unsigned>(1000 / g));
}

} // namespace

void writeExrParts(const std::string& path, const std::vector<ExrPart>& parts, const FileMetadata& meta) {
    if (parts.empty()) throw std::runtime_error(path + ": no image parts to write");
    for (const ExrPart& p : parts) {
        if (p.width <= 0 || p.height <= 0 || p.channels.empty())
            throw std::runtime_error(path + ": part '" + p.name + "' is empty");
        if (p.half.size() != p.channels.size() || p.pixels.size() != static_cast<size_t>(p.width) *
                                                                         static_cast<size_t>(p.height) *
                                                                         p.channels.size())
            throw std::runtime_error(path + ": part '" + p.name + "' has " + std::to_string(p.pixels.size()) +
                                     " values for " + std::to_string(p.channels.size()) + " channels of " +
                                     std::to_string(p.width) + "x" + std::to_string(p.height));
    }
    const Imath::Box2i display({0, 0}, {parts.front().width - 1, parts.front().height - 1});
    std::vector<Imf::Header> headers;
    for (size_t i = 0; i < parts.size(); ++i) {
        const ExrPart& p = parts[i];
        Imf::Header h(display, Imath::Box2i({0, 0}, {p.width - 1, p.height - 1}));
        h.compression() = Imf::ZIP_COMPRESSION;
        h.setType(Imf::SCANLINEIMAGE);
        if (parts.size() > 1) h.setName(p.name.empty() ? "rgba" : p.name);
        for (size_t c = 0; c < p.channels.size(); ++c)
            h.channels().insert(p.channels[c], Imf::Channel(p.half[c] ? Imf::HALF : Imf::FLOAT));
        // The file's metadata on every part: a part read alone still says where it came from.
        for (const auto& [k, v] : meta.text) h.insert(k, Imf::StringAttribute(v));
        for (const auto& [k, v] : meta.numbers) h.insert(k, Imf::FloatAttribute(static_cast<float>(v)));
        if (meta.worldToCamera) Imf::addWorldToCamera(h, toExr(*meta.worldToCamera));
        if (meta.worldToNDC) Imf::addWorldToNDC(h, toExr(*meta.worldToNDC));
        if (meta.framesPerSecond && *meta.framesPerSecond > 0)
            Imf::addFramesPerSecond(h, rationalFps(*meta.framesPerSecond));
        if (meta.chromaticities) Imf::addChromaticities(h, Imf::Chromaticities()); // Rec.709, D65
        if (!meta.captureDate.empty()) Imf::addCapDate(h, meta.captureDate);
        headers.push_back(h);
    }
    writeFileAtomically(path, [&](const std::string& temp) {
        try {
            Imf::MultiPartOutputFile file(temp.c_str(), headers.data(), static_cast<int>(headers.size()));
            for (size_t i = 0; i < parts.size(); ++i) {
                const ExrPart& p = parts[i];
                const size_t n = p.channels.size(),
                             count = static_cast<size_t>(p.width) * static_cast<size_t>(p.height);
                // One plane per channel in the file's own type (OpenEXR converts on reading, not writing).
                // Half: NaN and Inf stay as computed; a value past 65504 becomes Inf.
                std::vector<std::vector<Imath::half>> halves(n);
                std::vector<std::vector<float>> floats(n);
                Imf::FrameBuffer fb;
                for (size_t c = 0; c < n; ++c) {
                    if (p.half[c]) {
                        halves[c].resize(count);
                        for (size_t k = 0; k < count; ++k) halves[c][k] = Imath::half(p.pixels[k * n + c]);
                        fb.insert(p.channels[c],
                                  Imf::Slice(Imf::HALF, reinterpret_cast<char*>(halves[c].data()),
                                             sizeof(Imath::half),
                                             sizeof(Imath::half) * static_cast<size_t>(p.width)));
                    } else {
                        floats[c].resize(count);
                        for (size_t k = 0; k < count; ++k) floats[c][k] = p.pixels[k * n + c];
                        fb.insert(p.channels[c],
                                  Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(floats[c].data()),
                                             sizeof(float), sizeof(float) * static_cast<size_t>(p.width)));
                    }
                }
                Imf::OutputPart out(file, static_cast<int>(i));
                out.setFrameBuffer(fb);
                out.writePixels(p.height);
            }
        } catch (const std::exception& e) {
            std::remove(temp.c_str());
            throw std::runtime_error(path + ": EXR write failed (" + std::string(e.what()) + ")");
        }
    });
}

} // namespace easel
