// The scenario's readers: one per top-level key, each reading its key of one file onto the
// Scenario as the next file in a base chain would (a key left out keeps the base's value; a list
// given replaces the base's). applyFile (scenario.cpp) calls them in order; a new top-level key
// (muscles, bolus, motion, ...) adds one reader here, in a file of its own or beside its kin, and
// one line to applyFile.
//
// `root` is the file's top-level map, `dir` the folder its relative paths start from; s.file names
// the file in errors.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/io/scenario.h"
#include "engine/io/yaml_fields.h"

namespace quern::io {

// scenario_parts.cpp: where the geometry comes from and what the lower jaw weighs.
void readGeometry(YamlMap& root, Scenario& s, const std::string& dir);  // geometry
void readParts(YamlMap& root, Scenario& s, const std::string& dir);     // parts
void readLowerJaw(YamlMap& root, Scenario& s);                          // lower_jaw
// One part from a mesh file: what `parts` and an `add_part` edit share.
PartSettings readPart(YamlMap& p, const Scenario& s, const std::string& dir);

// scenario_contact.cpp: the surfaces' offsets, the contact law and pairs, what is reported, and
// what to do about an overlap at the start.
void readRegions(YamlMap& root, Scenario& s);             // regions
void readContact(YamlMap& root, Scenario& s);             // contact
void readReportRegions(YamlMap& root, Scenario& s);       // report_regions
void readInitialPenetration(YamlMap& root, Scenario& s);  // initial_penetration
// Each pair's law from the contact defaults and its own keys, once the whole chain is read.
void resolvePairs(Scenario& s);

// scenario_forces.cpp: the nodes on the lower jaw and the forces that act there.
void readNodes(YamlMap& root, Scenario& s);   // nodes
void readClench(YamlMap& root, Scenario& s);  // clench
void readLoads(YamlMap& root, Scenario& s);   // loads

// scenario_time.cpp: how long the run is, its steps, its phases and its output.
void readTime(YamlMap& root, Scenario& s);    // time
void readPhases(YamlMap& root, Scenario& s);  // phases
void readOutput(YamlMap& root, Scenario& s);  // output
// Once the whole chain is read: a time step or output interval longer than the run, phases out
// of order, ending at or before 0 or after the end. Each error names where it was written.
void checkTimes(const Scenario& s);

// scenario_muscles.cpp: the muscles, named groups of them and their excitations.
void readMuscles(YamlMap& root, Scenario& s, const std::string& dir);     // muscles
void readGroups(YamlMap& root, Scenario& s);                              // groups
void readExcitation(YamlMap& root, Scenario& s, const std::string& dir);  // excitation

// scenario_bolus.cpp: a food bolus between two teeth.
void readBolus(YamlMap& root, Scenario& s);      // bolus
void readBitePlate(YamlMap& root, Scenario& s);  // bite_plate (scenario_bite_plate.cpp)

// scenario_teeth.cpp: the lower teeth that move on their PDL, and the PDL's material.
void readTeeth(YamlMap& root, Scenario& s);  // teeth

// scenario_edits.cpp: the changes a derived case makes to its base's geometry.
void readEdits(YamlMap& root, Scenario& s, const std::string& dir);  // edits

// A time law (load_law.h) of quantities of dimension d, its table's values under `table_values`
// (scenario_forces.cpp: a load's F_N, an excitation's u).
LawSettings readLoadLaw(YamlMap m, Dimension d, const std::string& table_values);

// scenario_motion.cpp: the jaw driven by a motion (engine/io/motion_settings.h).
void readMotion(YamlMap& root, Scenario& s, const std::string& dir);  // motion

// Values several readers share (scenario_readers.cpp).
// A path field: expanded and resolved, with any error reported at the field.
std::string readPath(YamlMap& m, const std::string& key, const std::string& dir);
Jaw readJaw(YamlMap& m, const std::string& key, const std::string& default_value);
// `name` in seconds or as `name_t_dimless`, a fraction of the duration; empty if neither is given.
std::optional<TimeValue> readTimeValue(YamlMap& m, const std::string& name);

}  // namespace quern::io
