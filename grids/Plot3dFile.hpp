#pragma once
// Plot3D multi-block structured grid files (3-D, whole grid, no iblank
// written; iblank read and ignored). Layout: the block count, then (ni, nj, nk)
// of every block, then for each block all x, then all y, then all z, i running
// fastest. Three forms:
//   formatted    ASCII, free-form numbers (Fortran 'D' exponents accepted);
//   unformatted  Fortran sequential records, each framed by 4-byte length
//                markers: [nblocks] [dims of all blocks] [x y z of block 1] ...
//                (little- or big-endian, told by the markers);
//   binary       the same values without record markers ("C binary"),
//                little-endian.
// Coordinates may be double or single precision in the binary forms (told by
// the record lengths or the file size). A single-block file may leave out the
// block count: formatted when the first line holds 3 numbers, unformatted when
// the first record holds 12 bytes, binary when only that reading fits the file
// size. Plot3D carries no boundary information: see MultiBlockGrid.hpp.

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "grids/StructuredBlock.hpp"

namespace oversea {

/// How a Plot3D file stores its numbers.
enum class Plot3dForm { formatted, unformatted, binary };

/// "formatted", "unformatted" or "binary".
std::string to_string(Plot3dForm form);

/// The form of a Plot3D file judged from its first bytes: unformatted when
/// it starts with a consistent record of 4 or 12 bytes, formatted when its
/// start is printable text, binary otherwise.
Plot3dForm detect_plot3d_form(const std::string& bytes);

/// Reads every block of `file` in the given form (detected when nullopt).
/// Throws InputError naming the file and the position (line for formatted,
/// byte offset and record for the binary forms) and what was expected, for
/// truncated files, inconsistent counts or record markers, bad or non-finite
/// numbers, and data after the last block. Sizes announced in the header are
/// checked against the file size before anything is allocated for them.
std::vector<StructuredBlock> read_plot3d(const std::filesystem::path& file,
                                         std::optional<Plot3dForm> form = std::nullopt);

/// Like read_plot3d, from the file's content; `file` names it in messages.
std::vector<StructuredBlock> parse_plot3d(const std::string& bytes, const std::string& file,
                                          std::optional<Plot3dForm> form = std::nullopt);

/// Writes `blocks` as a multi-block file (with the block count) in `form`,
/// double precision, atomically. Throws InputError if the file cannot be written.
void write_plot3d(const std::filesystem::path& file, std::span<const StructuredBlock> blocks,
                  Plot3dForm form);

}  // namespace oversea
