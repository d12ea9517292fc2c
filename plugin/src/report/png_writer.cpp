#include "jawsim/plugin/report/png_writer.h"

#include <zlib.h>

#include <stdexcept>
#include <string>

#include "jawsim/fem_disk/io/atomic_file.h"

namespace jawsim::plugin::report {

namespace {

void appendBigEndian32(std::vector<std::uint8_t>* out, std::uint32_t value) {
  out->push_back(static_cast<std::uint8_t>(value >> 24));
  out->push_back(static_cast<std::uint8_t>(value >> 16));
  out->push_back(static_cast<std::uint8_t>(value >> 8));
  out->push_back(static_cast<std::uint8_t>(value));
}

/// Appends one chunk: length, type, data, CRC-32 over type and data.
void appendChunk(std::vector<std::uint8_t>* out, const char type[4], const std::vector<std::uint8_t>& data) {
  appendBigEndian32(out, static_cast<std::uint32_t>(data.size()));
  const std::size_t type_at = out->size();
  out->insert(out->end(), type, type + 4);
  out->insert(out->end(), data.begin(), data.end());
  const uLong crc = crc32(0L, out->data() + type_at, static_cast<uInt>(4 + data.size()));
  appendBigEndian32(out, static_cast<std::uint32_t>(crc));
}

}  // namespace

std::vector<std::uint8_t> encodePng(int width, int height, const std::vector<std::uint8_t>& rgb) {
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument("encodePng: the image is " + std::to_string(width) + " x " +
                                std::to_string(height) + " pixels; both must be positive");
  }
  const std::size_t row_bytes = 3 * static_cast<std::size_t>(width);
  if (rgb.size() != row_bytes * static_cast<std::size_t>(height)) {
    throw std::invalid_argument("encodePng: " + std::to_string(rgb.size()) + " bytes for a " +
                                std::to_string(width) + " x " + std::to_string(height) + " RGB image");
  }
  // The raw scanlines, each led by its filter type byte (0: None).
  std::vector<std::uint8_t> raw;
  raw.reserve((row_bytes + 1) * static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y) {
    raw.push_back(0);
    const auto row = rgb.begin() + static_cast<std::ptrdiff_t>(row_bytes * static_cast<std::size_t>(y));
    raw.insert(raw.end(), row, row + static_cast<std::ptrdiff_t>(row_bytes));
  }
  uLongf compressed_size = compressBound(static_cast<uLong>(raw.size()));
  std::vector<std::uint8_t> compressed(compressed_size);
  const int status = compress2(compressed.data(), &compressed_size, raw.data(), static_cast<uLong>(raw.size()),
                               Z_DEFAULT_COMPRESSION);
  if (status != Z_OK) throw std::runtime_error("encodePng: zlib compress2 failed with status " + std::to_string(status));
  compressed.resize(compressed_size);

  std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::vector<std::uint8_t> header;
  appendBigEndian32(&header, static_cast<std::uint32_t>(width));
  appendBigEndian32(&header, static_cast<std::uint32_t>(height));
  header.insert(header.end(), {8, 2, 0, 0, 0});  // bit depth, colour type RGB, deflate, filter 0, no interlace
  appendChunk(&png, "IHDR", header);
  appendChunk(&png, "IDAT", compressed);
  appendChunk(&png, "IEND", {});
  return png;
}

void writePngFile(const std::filesystem::path& path, int width, int height, const std::vector<std::uint8_t>& rgb) {
  const std::vector<std::uint8_t> png = encodePng(width, height, rgb);
  fem::AtomicFileWriter writer(path.string());
  writer.stream().write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
  writer.commit();
}

}  // namespace jawsim::plugin::report
