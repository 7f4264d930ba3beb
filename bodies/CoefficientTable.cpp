#include "bodies/CoefficientTable.hpp"

#include <cmath>
#include <fstream>
#include <istream>
#include <sstream>

#include "core/ClosestMatch.hpp"
#include "core/Error.hpp"

namespace oversea {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\"");
  if (b == std::string::npos)
    return "";
  const auto e = s.find_last_not_of(" \t\r\"");
  return s.substr(b, e - b + 1);
}

}  // namespace

CoefficientTable CoefficientTable::read(std::istream& in, const std::string& configuration,
                                        const std::string& source) {
  CoefficientTable table;
  std::string line;
  int line_number = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++line_number;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#')
      continue;
    const std::string where = source + ":" + std::to_string(line_number) + ": ";
    std::vector<std::string> fields;
    std::stringstream row(line);
    for (std::string f; std::getline(row, f, ',');)
      fields.push_back(trim(f));
    if (!header) {
      require_input(fields.size() == 4 && fields[0] == "plane" && fields[1] == "configuration" &&
                        fields[2] == "coefficient" && fields[3] == "value",
                    where + "expected the header 'plane,configuration,coefficient,value'");
      header = true;
      continue;
    }
    require_input(fields.size() == 4,
                  where + "expected 4 fields, got " + std::to_string(fields.size()));
    if (fields[1].find(configuration) == std::string::npos)
      continue;
    std::string name = fields[2];
    if (!name.empty() && name.back() == '\'')
      name.pop_back();
    std::size_t used = 0;
    Real value = 0;
    try {
      value = std::stod(fields[3], &used);
    } catch (const std::exception&) {
      used = 0;
    }
    require_input(used == fields[3].size() && used > 0 && std::isfinite(value),
                  where + "value of " + name + " is not a number: '" + fields[3] + "'");
    const auto it = table.m_values.find(name);
    require_input(it == table.m_values.end() || it->second == value,
                  where + name + " = " + fields[3] + " contradicts an earlier row for '" +
                      configuration + "'");
    table.m_values[name] = value;
  }
  require_input(header, source + ": no header line 'plane,configuration,coefficient,value'");
  require_input(!table.m_values.empty(),
                source + ": no coefficient for a configuration containing '" + configuration + "'");
  return table;
}

CoefficientTable CoefficientTable::read_file(const std::string& path,
                                             const std::string& configuration) {
  std::ifstream in(path);
  require_input(in.good(), "cannot open coefficient table '" + path + "'");
  return read(in, configuration, path);
}

Real CoefficientTable::value(const std::string& name) const {
  const auto it = m_values.find(name);
  if (it == m_values.end()) {
    std::vector<std::string> names;
    for (const auto& [n, v] : m_values)
      names.push_back(n);
    throw InputError("coefficient table has no '" + name + "'" +
                     did_you_mean(name, names, "present"));
  }
  return it->second;
}

std::map<std::string, Real> CoefficientTable::subset(const std::vector<std::string>& names) const {
  std::map<std::string, Real> out;
  for (const std::string& n : names) {
    const auto it = m_values.find(n);
    if (it != m_values.end())
      out.insert(*it);
  }
  return out;
}

}  // namespace oversea
