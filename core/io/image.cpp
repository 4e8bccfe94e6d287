#include "io/image.h"

#include "io/atomic_file.h"
#include "io/files.h"
#include "style/substrate.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace easel {
namespace {

// Decoded images are limited to 64 Mpixel by default (a 16384x16384 texture would need 4 GiB as floats);
// the environment variable EASEL_MAX_IMAGE_PIXELS (a positive whole number of pixels) overrides it.
constexpr uint64_t kDefaultMaxImagePixels = uint64_t(64) << 20;
constexpr const char* kMaxImagePixelsVariable = "EASEL_MAX_IMAGE_PIXELS";

uint64_t maxImagePixels() {
    const char* env = std::getenv(kMaxImagePixelsVariable);
    if (!env || !*env) return kDefaultMaxImagePixels;
    char* end = nullptr;
    errno = 0;
    const unsigned long long v = std::strtoull(env, &end, 10);
    if (errno != 0 || !end || *end != '\0' || v == 0 || env[0] == '-') return kDefaultMaxImagePixels;
    return v;
}

Image readFrom(std::unique_ptr<OIIO::ImageInput> in, const std::string& name) {
    if (!in) throw std::runtime_error(name + ": cannot read image (" + OIIO::geterror() + ")");
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
        throw std::runtime_error(name + ": image has no pixels");
    // The size comes from the header (ImageInput::open reads only that): refuse before decoding.
    const uint64_t pixels = static_cast<uint64_t>(spec.width) * static_cast<uint64_t>(spec.height);
    const uint64_t limit = maxImagePixels();
    if (pixels > limit || spec.nchannels > 16)
        throw std::runtime_error(name + ": image is too large (" + std::to_string(spec.width) + "x" +
                                 std::to_string(spec.height) + ", " + std::to_string(spec.nchannels) +
                                 " channels; the limit is " + std::to_string(limit) + " pixels, set " +
                                 kMaxImagePixelsVariable + " to change it)");
    Image img;
    img.width = spec.width;
    img.height = spec.height;
    img.channels = spec.nchannels;
    img.pixels.resize(static_cast<size_t>(img.width) * static_cast<size_t>(img.height) *
                      static_cast<size_t>(img.channels));
    if (!in->read_image(0, 0, 0, img.channels, OIIO::TypeDesc::FLOAT, img.pixels.data()))
        throw std::runtime_error(name + ": cannot decode image (" + in->geterror() + ")");
    in->close();
    for (float& p : img.pixels)
        if (!std::isfinite(p)) p = 0.0f; // no NaN or Inf enters the renderer from a file
    return img;
}

} // namespace

Image readImage(const std::string& path) {
    requireRegularFile(path); // a paper or texture path naming /dev/zero or a FIFO never hangs a load
    return readFrom(OIIO::ImageInput::open(path), path);
}

Image decodeImage(const std::vector<unsigned char>& bytes, const std::string& name) {
    if (bytes.empty()) throw std::runtime_error(name + ": empty image data");
    OIIO::Filesystem::IOMemReader reader(bytes.data(), bytes.size());
    OIIO::ImageSpec config;
    void* proxy = &reader;
    config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
    // The format is sniffed from the bytes; the name only has to carry a plausible extension.
    std::string ext = (bytes.size() > 3 && bytes[0] == 0x89 && bytes[1] == 'P') ? ".png" : ".jpg";
    return readFrom(OIIO::ImageInput::open("memory" + ext, &config), name);
}

namespace {

void writePng(const std::string& path, const Image& image, const FileMetadata& meta) {
    writeFileAtomically(path, [&](const std::string& temp) {
        // OIIO picks the format from the name: give the temporary file the same extension.
        std::string tempNamed = temp + ".png";
        auto out = OIIO::ImageOutput::create(tempNamed);
        if (!out)
            throw std::runtime_error(path + ": cannot create an image writer (" + OIIO::geterror() + ")");
        OIIO::ImageSpec spec(image.width, image.height, image.channels, OIIO::TypeDesc::UINT8);
        // PNG: zlib level 2 with the Sub filter encodes a 960x540 frame about 4x faster than libpng's
        // defaults (level 6, adaptive filters) for files about 18 % larger (docs/performance.md, sequences).
        spec.attribute("png:compressionLevel", 2);
        spec.attribute("png:filter", 16); // PNG_FILTER_SUB
        // Our alpha is coverage, not premultiplication: write colour as it is.
        spec.attribute("oiio:UnassociatedAlpha", 1);
        // The sRGB chunk (with gAMA and cHRM for readers that know only those).
        if (meta.chromaticities) spec.attribute("oiio:ColorSpace", "sRGB");
        // Text chunks: strings as they are, numbers printed.
        for (const auto& [k, v] : meta.text) spec.attribute(k, v);
        for (const auto& [k, v] : meta.numbers) {
            char buf[64];
            std::snprintf(buf, sizeof buf, "%.9g", v);
            spec.attribute(k, std::string(buf));
        }
        if (meta.framesPerSecond) {
            char buf[64];
            std::snprintf(buf, sizeof buf, "%.9g", *meta.framesPerSecond);
            spec.attribute("framesPerSecond", std::string(buf));
        }
        if (!meta.captureDate.empty()) spec.attribute("DateTime", meta.captureDate);
        if (!out->open(tempNamed, spec))
            throw std::runtime_error(path + ": cannot open for writing (" + out->geterror() + ")");
        // Bytes converted here (clamped, rounded to nearest) rather than by OpenImageIO: faster.
        std::vector<unsigned char> data(image.pixels.size());
        for (size_t i = 0; i < data.size(); ++i) {
            const float p = image.pixels[i];
            data[i] = static_cast<unsigned char>(std::isfinite(p) ? std::clamp(p, 0.0f, 1.0f) * 255.0f + 0.5f
                                                                  : 0.0f);
        }
        bool ok = out->write_image(OIIO::TypeDesc::UINT8, data.data());
        ok = out->close() && ok;
        if (!ok) {
            std::remove(tempNamed.c_str());
            throw std::runtime_error(path + ": write failed (" + out->geterror() + ")");
        }
        if (std::rename(tempNamed.c_str(), temp.c_str()) != 0)
            throw std::runtime_error(path + ": cannot stage the file");
    });
}

} // namespace

void writeImage(const std::string& path, const Image& image, const FileMetadata& meta) {
    if (image.width <= 0 || image.height <= 0 || image.channels <= 0)
        throw std::runtime_error(path + ": nothing to write (empty image)");
    const std::string ext = lowerExtension(path);
    if (ext == ".png") return writePng(path, image, meta);
    if (ext != ".exr")
        throw std::runtime_error(path + ": unsupported output format '" + ext + "' (use .png or .exr)");
    // Written as computed: a NaN or Inf that reached a target stays visible in the file (half floats hold
    // both), so a compositor or a test can see it.
    static const char* names[4] = {"R", "G", "B", "A"};
    ExrPart part;
    part.width = image.width;
    part.height = image.height;
    for (int c = 0; c < image.channels; ++c) {
        part.channels.push_back(image.channels == 1 ? "Y" : c < 4 ? names[c] : "C" + std::to_string(c));
        part.half.push_back(true);
    }
    part.pixels = image.pixels;
    writeExrParts(path, {part}, meta);
}

void decodeTexture(Texture& texture, const std::string& name) {
    const Image img = decodeImage(texture.encoded, name);
    texture.pixels.resize(img.pixels.size());
    for (size_t k = 0; k < img.pixels.size(); ++k)
        texture.pixels[k] =
            static_cast<unsigned char>(std::lround(std::clamp(img.pixels[k], 0.0f, 1.0f) * 255.0f));
    texture.width = img.width;
    texture.height = img.height;
    texture.channels = img.channels;
}

Image loadPaper(const std::string& path) {
    return paperFromHeight(readImage(path));
}

} // namespace easel
