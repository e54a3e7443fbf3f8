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

// A parameter's value in one case: a number, or a word (a choice such as `orientation:
// incisor_axis`) that is substituted as written.
struct ParameterValue {
  ParameterValue(double v = 0) : number(v) {}            // NOLINT: a number is a value
  ParameterValue(std::string w) : word(std::move(w)) {}  // NOLINT: so is a word
  double number = 0;
  std::string word;  // empty: a number
  bool isWord() const { return !word.empty(); }
  std::string text() const;  // as substituted (numbers round-trip exactly)
};

using ParameterValues = std::map<std::string, ParameterValue>;

// The changes with every ${name} replaced by its value, each node at its line in t.file. Throws
// InputError for a placeholder that names no parameter.
YAML::Node substitute(const CaseTemplate& t, const ParameterValues& values);

Scenario makeCase(const CaseTemplate& t, const ParameterValues& values);

// The same case as a standalone derived scenario file (base: the case file; the substituted
// changes).
std::string caseYaml(const CaseTemplate& t, const ParameterValues& values, const std::string& name);

}  // namespace quern::io
