/* -*- c++ -*- ----------------------------------------------------------
   CSPH & VD3 - LAMMPS plugins for shock physics
   Copyright (2026) CSPH & VD3 contributors.
   This software is distributed under the GNU General Public License
   version 2 (GPL-2.0), the license of LAMMPS.
------------------------------------------------------------------------- */

// the common part of the accessory fixes of fix csph that hold one sub-model for a range of
// atom types (fix csph/eos, fix csph/strength):
//   fix ID group <style> <types> <model> <params...>
//   fix ID group <style> <types> file <file> <entry>
// the types, the model's words from the command line or from an entry of a CSPH material
// file, errors that name the word at fault, and the per-atom fields the model declares

#ifndef LMP_FIX_CSPH_MODEL_H
#define LMP_FIX_CSPH_MODEL_H

#include "csph_fields.h"
#include "csph_submodel.h"

#include <memory>
#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixCSPHModel : public FixCSPHFields {
 public:
  FixCSPHModel(class LAMMPS *, int, char **);
  ~FixCSPHModel() override;
  void post_constructor() override;
  int setmask() override { return 0; }    // passive: fix csph calls the model

  int tlo, thi;          // atom types the model applies to
  std::string source;    // "command line" or "file entry"
  virtual const CSPH::SubModel *submodel() const = 0;

 protected:
  void log_model(const char *what, const std::string &name) const;    // "types 1*2 use ..."
  // builds the model with make(words, nused) of its family; stops with an error naming the
  // word at fault (on the command line, or in the file entry)
  template <class Base, class Make> std::unique_ptr<Base> build(Make make);

 private:
  std::vector<std::string> words;
  int offset;    // index in the fix's arguments of words[0]; -1: words from a file
  int nargs;     // number of the fix's arguments
  std::string file, entry;
  std::string id_fields;    // fix property/atom of the model's fields, if made
  std::vector<std::string> read_entry(int iarg);
  [[noreturn]] void parse_error(int iword, const std::string &msg);
  [[noreturn]] void unexpected_word(int iword);    // a word after the model's parameters
};

template <class Base, class Make> std::unique_ptr<Base> FixCSPHModel::build(Make make)
{
  int nused = 0;
  std::unique_ptr<Base> out;
  try {
    out = make(words, nused);
  } catch (CSPH::ParseError &err) {
    parse_error(err.iarg, err.msg);
  }
  if (nused != (int) words.size()) unexpected_word(nused);
  return out;
}

// the accessory of one family: the model built by the family's factory
template <class Base> class FixCSPHModelOf : public FixCSPHModel {
 public:
  using Factory = std::unique_ptr<Base> (*)(const std::vector<std::string> &, int &);
  FixCSPHModelOf(class LAMMPS *lmp, int narg, char **arg, Factory make, const char *what) :
      FixCSPHModel(lmp, narg, arg)
  {
    model = build<Base>(make);
    log_model(what, model->name);
  }
  const CSPH::SubModel *submodel() const override { return model.get(); }
  std::unique_ptr<Base> model;
};

}    // namespace LAMMPS_NS

#endif
