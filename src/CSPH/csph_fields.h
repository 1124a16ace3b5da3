/* -*- c++ -*- ----------------------------------------------------------
   CSPH & VD3 - LAMMPS plugins for shock physics
   Copyright (2026) CSPH & VD3 contributors.
   This software is distributed under the GNU General Public License
   version 2 (GPL-2.0), the license of LAMMPS.
------------------------------------------------------------------------- */

// per-atom fields of CSPH as an internal fix property/atom: they migrate with the atoms, are
// written to restarts, can be set with "set" and dumped. Data files: the fix that made them
// writes the fields that are state (FieldSpec::section) in sections of its own (DataSections)

#ifndef LMP_CSPH_FIELDS_H
#define LMP_CSPH_FIELDS_H

#include "csph_submodel.h"
#include "fix.h"
#include "pointers.h"

#include <cstdio>

namespace LAMMPS_NS {
namespace CSPH {

  // adds fix <id> all property/atom (writedata no) with those of the fields that do not exist
  // yet (the fields of one model used by two fixes are made once); returns the fields made
  // (none: no fix made)
  std::vector<FieldSpec> add_fields(LAMMPS *lmp, const std::string &id,
                                    const std::vector<FieldSpec> &fields);

  // the data file sections of the fields a fix made: section "<fix ID>_CSPH_<S>" holds, in
  // the order of the fields, those with FieldSpec::section S; a line is the atom ID and at
  // most MAXVALUES values written exactly and shortest ("{}" of fmt, at most 24 characters):
  // read_data (read_data.cpp MAXLINE 256, utils::fgets_trunc) reads at most 254 characters
  // of a line and drops the rest. FixCSPHFields forwards the fix's write_data_section_*() and
  // read_data_section() to these; read_data reads them with "fix <fix ID> NULL <section>"
  class DataSections : protected Pointers {
   public:
    static constexpr int MAXVALUES = 9;
    DataSections(LAMMPS *lmp) : Pointers(lmp) {}
    void set(const std::string &fixid, const std::vector<FieldSpec> &made);
    int count() const { return (int) sections.size(); }
    // " fix ID NULL <section>" for each section (header instead of NULL for the first), for
    // the log and errors
    std::string read_data_keywords(const std::string &fixid, const char *header = "NULL") const;
    void size(int m, int &nx, int &ny) const;
    void pack(int m, double **buf) const;
    void keyword(int m, FILE *fp) const;
    void write(int m, FILE *fp, int n, double **buf) const;
    bool read(const char *keyword, int n, char *buf, tagint id_offset) const;    // false: not ours

   private:
    struct Section {
      std::string name;
      std::vector<FieldSpec> fields;
      int nvalues;
    };
    std::vector<Section> sections;
  };

}    // namespace CSPH

// a CSPH fix that makes per-atom fields (fix csph, the models' fixes): write_data writes the
// sections of those of its fields that are state, read_data reads them
class FixCSPHFields : public Fix {
 public:
  FixCSPHFields(class LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg), data(lmp) {}
  void write_data_section_size(int m, int &nx, int &ny) override { data.size(m, nx, ny); }
  void write_data_section_pack(int m, double **buf) override { data.pack(m, buf); }
  void write_data_section_keyword(int m, FILE *fp) override { data.keyword(m, fp); }
  void write_data_section(int m, FILE *fp, int n, double **buf, int) override
  {
    data.write(m, fp, n, buf);
  }
  void read_data_section(char *keyword, int n, char *buf, tagint id_offset) override;
  bigint read_data_skip_lines(char *) override { return -1; }    // a line per atom
  std::string read_data_keywords(const char *header = "NULL") const
  {
    return data.read_data_keywords(id, header);
  }

 protected:
  // the fields this fix made (CSPH::add_fields): their sections
  void set_data_sections(const std::vector<CSPH::FieldSpec> &made);

 private:
  CSPH::DataSections data;
};

}    // namespace LAMMPS_NS

#endif
