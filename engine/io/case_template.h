// A case built from a base scenario and a block of changes with ${parameter} placeholders: the
// cases of a sweep and the evaluations of a rehabilitation optimiser. The changes are written
// exactly as a derived scenario's keys (contact, edits, regions, loads, ...).
#pragma once

#include <map>
#include <string>

#include "engine/io/scenario.h"

namespace quern::io {

struct CaseTemplate {
  std::string case_file;  // the base scenario (resolved)
  YAML::Node changes;     // scenario keys; scalars may hold ${name} placeholders
  std::string file;       // where the template was written (for messages)
  std::string dir;        // paths in the changes are relative to it
  // The study file's text: every case parses its `changes` from it afresh, so that the nodes keep
  // their lines in the study (yaml-cpp's copies drop them) and errors point there. Empty: copy
  // `changes` (errors then have no line).
  std::string source_yaml;
};

using ParameterValues = std::map<std::string, double>;

// The changes with every ${name} replaced by its value, each node at its line in t.file. Throws
// InputError for a placeholder that names no parameter.
YAML::Node substitute(const CaseTemplate& t, const ParameterValues& values);

Scenario makeCase(const CaseTemplate& t, const ParameterValues& values);

// The same case as a standalone derived scenario file (base: the case file; the substituted
// changes).
std::string caseYaml(const CaseTemplate& t, const ParameterValues& values, const std::string& name);

}  // namespace quern::io
