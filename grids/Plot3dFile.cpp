#include "grids/Plot3dFile.hpp"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "core/AtomicFile.hpp"
#include "core/Error.hpp"
#include "grids/GridTextReader.hpp"

namespace oversea {
namespace {

std::string block_text(std::size_t b) {
  return "block " + std::to_string(b + 1);
}

constexpr const char* k_axis[3] = {"x", "y", "z"};
constexpr const char* k_dimension[3] = {"ni", "nj", "nk"};

std::uint32_t swap_bytes(std::uint32_t v) {
  return (v >> 24) | ((v >> 8) & 0xff00u) | ((v << 8) & 0xff0000u) | (v << 24);
}

// Point count of a block whose dims come from a file, failing through `fail`
// before the product can overflow or exceed `limit` (what the file can hold).
template <class Fail>
std::uint64_t checked_points(const std::array<Index, 3>& dims, std::uint64_t limit, Fail&& fail) {
  std::uint64_t n = 1;
  for (Index d : dims) {
    if (d > 0 && n > limit / static_cast<std::uint64_t>(d)) {
      fail();
      return limit + 1;  // for a `fail` that only records the failure
    }
    n *= static_cast<std::uint64_t>(d);
  }
  return n;
}

std::string dims_text(const std::array<Index, 3>& d) {
  return std::to_string(d[0]) + " x " + std::to_string(d[1]) + " x " + std::to_string(d[2]);
}

// ---- formatted -------------------------------------------------------------

std::vector<StructuredBlock> parse_formatted(const std::string& bytes, const std::string& file) {
  GridTextReader r(bytes, file);
  if (!r.next_line()) {
    throw InputError(file +
                     ": empty file; expected a formatted Plot3D grid (block count, dimensions, "
                     "coordinates)");
  }
  auto dimension = [&](std::string_view token, std::size_t b, int d) {
    return static_cast<Index>(
        r.integer(token, block_text(b) + " dimension " + k_dimension[d], 1, INT32_MAX));
  };
  std::vector<std::array<Index, 3>> dims;
  if (r.tokens().size() == 3) {
    // A single-block file without the block count.
    dims.push_back({dimension(r.tokens()[0], 0, 0), dimension(r.tokens()[1], 0, 1),
                    dimension(r.tokens()[2], 0, 2)});
  } else if (r.tokens().size() == 1) {
    const auto n_blocks =
        static_cast<std::size_t>(r.integer(r.tokens()[0], "the block count", 1, INT32_MAX));
    // Each block's dimensions need at least 6 characters ("1 1 1 ").
    if (n_blocks > r.remaining_bytes() / 6 + 1) {
      r.fail("the block count is " + std::to_string(n_blocks) + ", but only " +
             std::to_string(r.remaining_bytes()) +
             " bytes follow; expected a block count that the file can hold");
    }
    while (dims.size() < n_blocks) {
      if (!r.next_line()) {
        r.fail("end of file after the dimensions of " + std::to_string(dims.size()) + " of " +
               std::to_string(n_blocks) + " blocks; expected 3 block dimensions (ni nj nk) each");
      }
      const auto& t = r.tokens();
      if (t.size() % 3 != 0) {
        r.fail("expected 3 block dimensions (ni nj nk) for each block on the line, got " +
               std::to_string(t.size()) + " values (2-D files are not read)");
      }
      if (dims.size() + t.size() / 3 > n_blocks) {
        r.fail("the line holds dimensions of " + std::to_string(dims.size() + t.size() / 3) +
               " blocks, but the block count is " + std::to_string(n_blocks));
      }
      for (std::size_t v = 0; v < t.size(); v += 3) {
        const std::size_t b = dims.size();
        dims.push_back(
            {dimension(t[v], b, 0), dimension(t[v + 1], b, 1), dimension(t[v + 2], b, 2)});
      }
    }
  } else {
    r.fail(
        "expected the block count (multi-block file) or 3 block dimensions ni nj nk (single "
        "block) on the first line, got " +
        std::to_string(r.tokens().size()) + " values");
  }

  // Every value needs a character and a separator: check the announced
  // counts against what is left before allocating for them.
  const std::uint64_t limit = r.remaining_bytes() / 2 + 1;
  std::uint64_t total = 0;
  for (std::size_t b = 0; b < dims.size(); ++b) {
    auto too_many = [&] {
      r.fail(block_text(b) + " has " + dims_text(dims[b]) + " points, more than the " +
             std::to_string(r.remaining_bytes()) +
             " bytes after the header can hold; expected dimensions that match the data");
    };
    const std::uint64_t n = checked_points(dims[b], limit, too_many);
    total += 3 * n;
    if (total > limit || total > static_cast<std::uint64_t>(INT32_MAX))
      too_many();
  }

  std::vector<StructuredBlock> blocks(dims.size());
  for (std::size_t b = 0; b < dims.size(); ++b) {
    StructuredBlock& block = blocks[b];
    block.dims = dims[b];
    const Index n = block.n_points();
    block.points.resize(n);
    for (int axis = 0; axis < 3; ++axis) {
      for (Index p = 0; p < n; ++p) {
        std::string_view token;
        if (!r.next_token(token)) {
          r.fail("end of file in " + block_text(b) + " after " + std::to_string(axis * n + p) +
                 " of its " + std::to_string(3 * n) + " coordinates; expected x, y, z of " +
                 dims_text(block.dims) + " points");
        }
        block.points[p][axis] = r.real(token, [&] {
          return block_text(b) + " " + k_axis[axis] + " of point " + std::to_string(p + 1);
        });
      }
    }
  }
  std::string_view extra;
  if (r.next_token(extra)) {
    r.fail("unexpected value '" + std::string(extra) + "' after the last block (" +
           block_text(blocks.size() - 1) +
           "); expected the end of the file (formatted iblank arrays are not read)");
  }
  return blocks;
}

// ---- binary forms ----------------------------------------------------------

// Reads fixed-size values of either byte order from a byte string, with
// every position checked.
class ByteCursor {
 public:
  ByteCursor(const std::string& bytes, const std::string& file, bool big_endian)
      : m_bytes(bytes), m_file(file), m_big(big_endian) {}

  template <class T>
  T at(std::size_t offset) const {
    if (offset + sizeof(T) > m_bytes.size())
      fail(offset, "end of file; expected " + std::to_string(sizeof(T)) + " more bytes");
    char raw[sizeof(T)];
    std::memcpy(raw, m_bytes.data() + offset, sizeof(T));
    if (m_big != (std::endian::native == std::endian::big))
      std::reverse(raw, raw + sizeof(T));
    T v;
    std::memcpy(&v, raw, sizeof(T));
    return v;
  }
  std::size_t size() const { return m_bytes.size(); }
  [[noreturn]] void fail(std::size_t offset, const std::string& what) const {
    throw InputError(m_file + ": byte " + std::to_string(offset) + ": " + what);
  }

 private:
  const std::string& m_bytes;
  const std::string& m_file;
  bool m_big;
};

// How a block's coordinates are stored in a binary form.
struct Precision {
  std::size_t real_size = 8;  // 8 double, 4 single
  bool iblank = false;        // N 4-byte integers follow the coordinates
  std::uint64_t bytes(std::uint64_t n) const { return n * (3 * real_size + (iblank ? 4 : 0)); }
};

// The precision whose block size is `bytes` for n points, if any.
std::optional<Precision> precision_for(std::uint64_t bytes, std::uint64_t n) {
  for (const Precision p :
       {Precision{8, false}, Precision{4, false}, Precision{8, true}, Precision{4, true}}) {
    if (p.bytes(n) == bytes)
      return p;
  }
  return std::nullopt;
}

std::string sizes_text(std::uint64_t n) {
  return std::to_string(24 * n) + " (x, y, z of " + std::to_string(n) +
         " points in double precision) or " + std::to_string(12 * n) + " (single), plus " +
         std::to_string(4 * n) + " with iblank";
}

// Reads one block's coordinates at `offset`; `where` names the record.
void read_coordinates(const ByteCursor& c, std::size_t offset, Precision precision,
                      StructuredBlock& block, const std::string& where) {
  const Index n = block.n_points();
  block.points.resize(n);
  for (int axis = 0; axis < 3; ++axis) {
    for (Index p = 0; p < n; ++p) {
      const std::size_t at =
          offset + (static_cast<std::size_t>(axis) * n + p) * precision.real_size;
      const Real v = precision.real_size == 8 ? c.at<double>(at) : c.at<float>(at);
      if (!std::isfinite(v)) {
        c.fail(at, where + ": " + k_axis[axis] + " of point " + std::to_string(p + 1) +
                       " is not finite; expected a coordinate");
      }
      block.points[p][axis] = v;
    }
  }
}

std::array<Index, 3> read_dims(const ByteCursor& c, std::size_t offset, std::size_t b) {
  std::array<Index, 3> d;
  for (int k = 0; k < 3; ++k) {
    const std::size_t at = offset + 4 * k;
    d[k] = c.at<std::int32_t>(at);
    if (d[k] < 1) {
      c.fail(at, block_text(b) + " dimension " + k_dimension[k] + " is " + std::to_string(d[k]) +
                     "; expected a positive point count");
    }
  }
  return d;
}

// A Fortran sequential record: 4-byte length, data, the same length again.
struct Record {
  std::size_t start = 0;  // offset of the leading marker
  std::size_t data = 0;   // offset of the data
  std::uint64_t length = 0;
  int number = 0;  // from 1
};

std::vector<StructuredBlock> parse_unformatted(const std::string& bytes, const std::string& file) {
  // The first marker (4 or 12) tells the byte order.
  bool big = false;
  if (bytes.size() >= 4) {
    const ByteCursor le(bytes, file, false);
    const auto m = le.at<std::uint32_t>(0);
    big = m != 4 && m != 12 && (swap_bytes(m) == 4 || swap_bytes(m) == 12);
  }
  const ByteCursor c(bytes, file, big);
  std::size_t position = 0;
  int number = 0;
  auto next_record = [&]() {
    Record r;
    r.start = position;
    r.number = ++number;
    const std::string name = "record " + std::to_string(r.number);
    if (position + 4 > c.size())
      c.fail(position, "end of file; expected " + name + " (a 4-byte record marker)");
    r.length = c.at<std::uint32_t>(position);
    r.data = position + 4;
    if (r.length > c.size() - r.data || c.size() - r.data - r.length < 4) {
      c.fail(position, name + " announces " + std::to_string(r.length) + " bytes, but only " +
                           std::to_string(c.size() - r.data) +
                           " follow; expected a whole record and its end marker (truncated "
                           "file, or not Fortran unformatted)");
    }
    const auto end = c.at<std::uint32_t>(r.data + r.length);
    if (end != r.length) {
      c.fail(r.data + r.length, name + " ends with marker " + std::to_string(end) +
                                    " but started with " + std::to_string(r.length) +
                                    "; expected equal 4-byte record markers");
    }
    position = r.data + r.length + 4;
    return r;
  };

  std::vector<std::array<Index, 3>> dims;
  const Record first = next_record();
  if (first.length == 12) {
    dims.push_back(read_dims(c, first.data, 0));
  } else if (first.length == 4) {
    const auto n_blocks = c.at<std::int32_t>(first.data);
    if (n_blocks < 1)
      c.fail(first.data, "the block count is " + std::to_string(n_blocks) + "; expected >= 1");
    const Record header = next_record();
    if (header.length != 12 * static_cast<std::uint64_t>(n_blocks)) {
      c.fail(header.start, "record 2 holds " + std::to_string(header.length) + " bytes; expected " +
                               std::to_string(12 * static_cast<std::uint64_t>(n_blocks)) +
                               " (ni, nj, nk of each of " + std::to_string(n_blocks) +
                               " blocks as 4-byte integers)");
    }
    for (std::int32_t b = 0; b < n_blocks; ++b)
      dims.push_back(read_dims(c, header.data + 12 * static_cast<std::size_t>(b), b));
  } else {
    c.fail(0, "record 1 holds " + std::to_string(first.length) +
                  " bytes; expected 4 (the block count) or 12 (ni, nj, nk of a single block)");
  }

  std::vector<StructuredBlock> blocks(dims.size());
  for (std::size_t b = 0; b < dims.size(); ++b) {
    const Record r = next_record();
    const std::string where = "record " + std::to_string(r.number) + " (" + block_text(b) + ")";
    // The record fits the file, so a block whose points outnumber its bytes is wrong.
    const std::uint64_t n = checked_points(dims[b], r.length, [&] {
      c.fail(r.start, where + " holds " + std::to_string(r.length) + " bytes, too few for " +
                          dims_text(dims[b]) + " points");
    });
    const auto precision = precision_for(r.length, n);
    if (!precision || n > static_cast<std::uint64_t>(INT32_MAX)) {
      c.fail(r.start, where + " holds " + std::to_string(r.length) + " bytes; expected " +
                          sizes_text(n) + " for " + dims_text(dims[b]) + " points");
    }
    blocks[b].dims = dims[b];
    read_coordinates(c, r.data, *precision, blocks[b], where);
  }
  if (position != c.size()) {
    c.fail(position, std::to_string(c.size() - position) + " bytes after the last block (" +
                         block_text(blocks.size() - 1) + "); expected the end of the file");
  }
  return blocks;
}

// The blocks of a raw binary file if `header_size` bytes of header announce
// `dims` and the rest of the file fits them in one precision; nullopt if not.
std::optional<std::vector<StructuredBlock>> try_binary(
    const ByteCursor& c, std::size_t header_size, const std::vector<std::array<Index, 3>>& dims) {
  if (header_size > c.size())
    return std::nullopt;
  const std::uint64_t data = c.size() - header_size;
  std::vector<std::uint64_t> counts;
  std::uint64_t total = 0;
  for (const auto& d : dims) {
    if (d[0] < 1 || d[1] < 1 || d[2] < 1)
      return std::nullopt;
    bool too_many = false;
    const std::uint64_t n = checked_points(d, data, [&] { too_many = true; });
    if (too_many)
      return std::nullopt;
    counts.push_back(n);
    total += n;
    if (total > data)
      return std::nullopt;
  }
  const auto precision = precision_for(data, total);
  if (!precision || total > static_cast<std::uint64_t>(INT32_MAX))
    return std::nullopt;
  std::vector<StructuredBlock> blocks(dims.size());
  std::size_t offset = header_size;
  for (std::size_t b = 0; b < dims.size(); ++b) {
    blocks[b].dims = dims[b];
    read_coordinates(c, offset, *precision, blocks[b], block_text(b));
    offset += precision->bytes(counts[b]);
  }
  return blocks;
}

std::vector<StructuredBlock> parse_binary(const std::string& bytes, const std::string& file) {
  const ByteCursor c(bytes, file, false);
  if (bytes.size() < 12) {
    c.fail(bytes.size(),
           "end of file; expected a binary Plot3D header (the block count and "
           "ni, nj, nk of each block as 4-byte integers)");
  }
  const auto n_blocks = c.at<std::int32_t>(0);
  std::vector<std::array<Index, 3>> dims;
  // A multi-block header first; the block count bounds what is read.
  if (n_blocks >= 1 && 4 + 12 * static_cast<std::uint64_t>(n_blocks) <= bytes.size()) {
    for (std::int32_t b = 0; b < n_blocks; ++b) {
      const std::size_t at = 4 + 12 * static_cast<std::size_t>(b);
      dims.push_back(
          {c.at<std::int32_t>(at), c.at<std::int32_t>(at + 4), c.at<std::int32_t>(at + 8)});
    }
    if (auto blocks = try_binary(c, 4 + 12 * static_cast<std::size_t>(n_blocks), dims))
      return std::move(*blocks);
  }
  const std::array<Index, 3> single = {c.at<std::int32_t>(0), c.at<std::int32_t>(4),
                                       c.at<std::int32_t>(8)};
  if (auto blocks = try_binary(c, 12, {single}))
    return std::move(*blocks);
  c.fail(0, "the header (block count " + std::to_string(n_blocks) +
                ") does not match the file size of " + std::to_string(bytes.size()) +
                " bytes; expected a block count, ni, nj, nk of each block as 4-byte "
                "little-endian integers, then x, y, z of each block in double or single "
                "precision (or set the form: formatted or unformatted)");
}

template <class T>
void put(std::string& out, T v) {
  char raw[sizeof(T)];
  std::memcpy(raw, &v, sizeof(T));
  if constexpr (std::endian::native == std::endian::big)
    std::reverse(raw, raw + sizeof(T));
  out.append(raw, sizeof(T));
}

}  // namespace

std::string to_string(Plot3dForm form) {
  switch (form) {
    case Plot3dForm::formatted:
      return "formatted";
    case Plot3dForm::unformatted:
      return "unformatted";
    case Plot3dForm::binary:
      return "binary";
  }
  return "unknown";
}

Plot3dForm detect_plot3d_form(const std::string& bytes) {
  for (const bool big : {false, true}) {
    if (bytes.size() < 8)
      break;
    const std::string none;
    const ByteCursor c(bytes, none, big);
    const auto m = c.at<std::uint32_t>(0);
    if ((m == 4 || m == 12) && bytes.size() >= 8 + m && c.at<std::uint32_t>(4 + m) == m)
      return Plot3dForm::unformatted;
  }
  const std::size_t n = std::min<std::size_t>(bytes.size(), 512);
  const bool text = std::all_of(bytes.begin(), bytes.begin() + n, [](char ch) {
    const auto u = static_cast<unsigned char>(ch);
    return (u >= 32 && u < 127) || u == '\n' || u == '\r' || u == '\t';
  });
  return text ? Plot3dForm::formatted : Plot3dForm::binary;
}

std::vector<StructuredBlock> parse_plot3d(const std::string& bytes, const std::string& file,
                                          std::optional<Plot3dForm> form) {
  switch (form.value_or(detect_plot3d_form(bytes))) {
    case Plot3dForm::formatted:
      return parse_formatted(bytes, file);
    case Plot3dForm::unformatted:
      return parse_unformatted(bytes, file);
    case Plot3dForm::binary:
      return parse_binary(bytes, file);
  }
  throw std::logic_error("parse_plot3d: unknown form");
}

std::vector<StructuredBlock> read_plot3d(const std::filesystem::path& file,
                                         std::optional<Plot3dForm> form) {
  return parse_plot3d(read_grid_file(file), file.string(), form);
}

void write_plot3d(const std::filesystem::path& file, std::span<const StructuredBlock> blocks,
                  Plot3dForm form) {
  std::string out;
  if (form == Plot3dForm::formatted) {
    out += std::to_string(blocks.size()) + "\n";
    for (const StructuredBlock& b : blocks)
      out += std::to_string(b.dims[0]) + " " + std::to_string(b.dims[1]) + " " +
             std::to_string(b.dims[2]) + "\n";
    char buffer[32];
    for (const StructuredBlock& b : blocks) {
      for (int axis = 0; axis < 3; ++axis) {
        // Shortest text that reads back to the same double, five to a line.
        for (std::size_t p = 0; p < b.points.size(); ++p) {
          const auto end = std::to_chars(buffer, buffer + sizeof buffer, b.points[p][axis]).ptr;
          out.append(buffer, end);
          out += (p % 5 == 4 || p + 1 == b.points.size()) ? '\n' : ' ';
        }
      }
    }
  } else {
    const bool records = form == Plot3dForm::unformatted;
    auto record = [&](std::uint32_t length, auto&& body) {
      if (records)
        put(out, length);
      body();
      if (records)
        put(out, length);
    };
    record(4, [&] { put(out, static_cast<std::int32_t>(blocks.size())); });
    record(static_cast<std::uint32_t>(12 * blocks.size()), [&] {
      for (const StructuredBlock& b : blocks)
        for (Index d : b.dims)
          put(out, static_cast<std::int32_t>(d));
    });
    for (const StructuredBlock& b : blocks) {
      record(static_cast<std::uint32_t>(24 * b.points.size()), [&] {
        for (int axis = 0; axis < 3; ++axis)
          for (const Vec3& p : b.points)
            put(out, static_cast<double>(p[axis]));
      });
    }
  }
  write_file_atomically(file, out);
}

}  // namespace oversea
