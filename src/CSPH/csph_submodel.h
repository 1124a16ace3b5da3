/* -*- c++ -*- ----------------------------------------------------------
   CSPH & VD3 - LAMMPS plugins for shock physics
   Copyright (2026) CSPH & VD3 contributors.
   This software is distributed under the GNU General Public License
   version 2 (GPL-2.0), the license of LAMMPS.
------------------------------------------------------------------------- */

// Sub-models of a CSPH material, in families (as GRANULAR's GranSubMod classes): equation of
// state (csph_eos.h), strength (csph_strength.h), damage (csph_damage.h) and the pair
// fracture rule (csph_fracture.h); a model is a new file of its family
// (a class and a line in its registry) rather than a flag in the pair style or hub.
// A sub-model is what a restart or a log needs to rebuild it (its name and coefficients as
// given) and declares the per-atom fields it keeps, so that fix csph allocates only the fields
// of the models in use.

#ifndef LMP_CSPH_SUBMODEL_H
#define LMP_CSPH_SUBMODEL_H

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace LAMMPS_NS {
namespace CSPH {

  // one per-atom field of fix property/atom: d_<name> (cols = 0) or d2_<name> <cols>; ghost:
  // the pair style reads it on ghost atoms, so fix csph sends it with the evaluation state
  struct FieldSpec {
    std::string name;
    int cols;
    bool ghost = false;
    // the data file section of the field ("<fix ID>_CSPH_<section>": csph_fields.h); nullptr
    // for a field that setup computes anew from the others (a rate, P, c): not in data files
    const char *section = nullptr;
  };

  enum class Family { EOS, STRENGTH, DAMAGE, FRACTURE };

  class SubModel {
   public:
    virtual ~SubModel() = default;
    virtual Family family() const = 0;
    // per-atom history the model keeps (none for an equation of state of a fluid)
    virtual std::vector<FieldSpec> fields() const { return {}; }
    std::string name;              // model keyword, e.g. "mie/gruneisen"
    std::vector<double> coeffs;    // as given, for the log and restarts
  };

  // the strength family (deviatoric stress, csph_strength.h) and the damage family (failure,
  // csph_damage.h) derive from SubModel

  // a model's coefficients did not parse: the index of the word at fault in the words given to
  // the factory, and why
  struct ParseError {
    int iarg;
    std::string msg;
  };

  // the hand-written registry of a family: keyword and the parser that builds the model from
  // the words after the keyword (it advances i past the words it uses)
  template <class Base> struct Registration {
    const char *keyword;
    std::unique_ptr<Base> (*parse)(const std::vector<std::string> &words, int &i);
  };

  // the model of a family's registry named by words[0], parsed from the words after it; nused:
  // the number of words it took. ParseError for an empty or unknown name ("missing <family>
  // model", "unknown <family> model <name>")
  template <class Base, size_t N>
  std::unique_ptr<Base> make_model(const Registration<Base> (&registry)[N],
                                   const std::vector<std::string> &words, int &nused,
                                   const std::string &family)
  {
    if (words.empty()) throw ParseError{0, "missing " + family + " model"};
    for (const auto &m : registry) {
      if (words[0] != m.keyword) continue;
      int i = 1;
      std::unique_ptr<Base> out = m.parse(words, i);
      out->name = words[0];
      nused = i;
      return out;
    }
    throw ParseError{0, "unknown " + family + " model " + words[0]};
  }

  // the keywords of a registry, in its order
  template <class Base, size_t N>
  std::vector<std::string> model_names(const Registration<Base> (&registry)[N])
  {
    std::vector<std::string> names;
    for (const auto &m : registry) names.emplace_back(m.keyword);
    return names;
  }

  // shared by the parsers: word i as a number, or a ParseError naming it
  double parse_number(const std::vector<std::string> &words, int i, const char *what);
  // optional trailing "keyword value" pairs of a model: name -> where to store; stops at the
  // first word that is not one of them
  void parse_keywords(const std::vector<std::string> &words, int &i,
                      const std::vector<std::pair<std::string, double *>> &kw);

}    // namespace CSPH
}    // namespace LAMMPS_NS

#endif
