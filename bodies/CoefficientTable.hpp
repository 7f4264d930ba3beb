#pragma once
// Reader of hydrodynamic coefficient tables in the format of
// reference/suboff_coefficients.csv: '#'-comment lines (possibly quoted), a
// header "plane,configuration,coefficient,value", then one coefficient a row.

#include <iosfwd>
#include <map>
#include <string>
#include <vector>

#include "bodies/BodyTypes.hpp"

namespace oversea {

/// Named nondimensional coefficients of one model configuration.
class CoefficientTable {
 public:
  /// Rows of `in` whose configuration contains `configuration` (e.g. "fully
  /// appended WITH ring wing 1", which Roddy numbers Config 1 in the vertical
  /// and Config 2 in the horizontal plane). Names lose their prime
  /// ("Z_wdot'" → "Z_wdot"); `source` labels errors. InputError on a
  /// malformed row (with its line), a bad number, no matching row, or a name
  /// given twice with different values.
  static CoefficientTable read(std::istream& in, const std::string& configuration,
                               const std::string& source = "coefficient table");
  /// read() from the file at `path` (InputError if it cannot be opened).
  static CoefficientTable read_file(const std::string& path, const std::string& configuration);

  /// Whether `name` is in the table.
  bool has(const std::string& name) const { return m_values.count(name) > 0; }
  /// Value of `name`; InputError listing the names present if absent.
  Real value(const std::string& name) const;
  /// The entries whose names are in `names` (the others are left out), e.g.
  /// coefficient_names() for CoefficientHydrodynamicsOptions.
  std::map<std::string, Real> subset(const std::vector<std::string>& names) const;
  /// All entries.
  const std::map<std::string, Real>& values() const { return m_values; }

 private:
  std::map<std::string, Real> m_values;
};

}  // namespace oversea
