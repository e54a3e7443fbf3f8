// Reader of `teeth` (engine/io/scenario_readers.h; docs/scenarios.md):
//   teeth: {mobile: [46, 47] | all, pdl: {ogden_mu_Pa: 50, ogden_alpha: 230, thickness_um: 250}}
#include "engine/geometry/tooth_numbering.h"
#include "engine/io/scenario_readers.h"

namespace quern::io {

void readTeeth(YamlMap& root, Scenario& s) {
  auto t = root.map("teeth");
  if (!t) return;
  TeethSettings out = s.teeth;
  // Where teeth.mobile was written: the model builder's errors about the listed teeth name it.
  out.at = {s.file, t->has("mobile") ? t->lineOf("mobile") : t->line()};
  if (auto node = t->node("mobile")) {
    out.mobile.clear();
    out.all_mobile = node->IsScalar() && node->as<std::string>() == "all";
    if (!out.all_mobile) {
      if (!node->IsSequence())
        throw t->error("mobile", "the lower teeth on their PDL: a list of FDI numbers, or all");
      for (const std::string& n : t->stringList("mobile")) {
        const auto fdi = toothNumber("T" + n);
        if (!fdi || toothJaw(*fdi) != Jaw::kLower)
          throw t->error("mobile", "'" + n +
                                       "' is not a lower tooth (31-38, 41-48): only the lower "
                                       "jaw's teeth move on their PDL");
        out.mobile.push_back(*fdi);
      }
    }
  }
  if (auto p = t->map("pdl")) {
    PdlSettings& pdl = out.pdl;
    pdl.ogden_mu_Pa =
        p->quantity("ogden_mu", Dimension::kPressure, pdl.ogden_mu_Pa, Range::positive());
    pdl.ogden_alpha = p->number("ogden_alpha", pdl.ogden_alpha, {1.0, 1e4, false});
    pdl.thickness_m =
        p->quantity("thickness", Dimension::kLength, pdl.thickness_m, Range::positive());
    p->rejectUnknown();
  }
  t->rejectUnknown();
  s.teeth = out;
}

}  // namespace quern::io
