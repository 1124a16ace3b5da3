/* ----------------------------------------------------------------------
   CSPH & VD3 - LAMMPS plugins for shock physics
   Copyright (2026) CSPH & VD3 contributors.
   This software is distributed under the GNU General Public License
   version 2 (GPL-2.0), the license of LAMMPS.
------------------------------------------------------------------------- */

#include "csph_fields.h"

#include "atom.h"
#include "error.h"
#include "fmt/format.h"
#include "modify.h"
#include "tokenizer.h"

#include <cstring>

using namespace LAMMPS_NS;
using namespace LAMMPS_NS::CSPH;

std::vector<FieldSpec> LAMMPS_NS::CSPH::add_fields(LAMMPS *lmp, const std::string &id,
                                                   const std::vector<FieldSpec> &fields)
{
  std::string cmd = fmt::format("{} all property/atom", id);
  std::vector<FieldSpec> made;
  int flag, cols;
  for (const auto &f : fields) {
    if (lmp->atom->find_custom(f.name.c_str(), flag, cols) >= 0) continue;
    cmd += f.cols ? fmt::format(" d2_{} {}", f.name, f.cols) : fmt::format(" d_{}", f.name);
    made.push_back(f);
  }
  // ghosts get what the pair style needs from fix csph's own forward communication; the
  // fix that made the fields writes their data file sections (DataSections)
  if (!made.empty()) lmp->modify->add_fix(cmd + " ghost no writedata no");
  return made;
}

/* ---------------------------------------------------------------------- */

void DataSections::set(const std::string &fixid, const std::vector<FieldSpec> &made)
{
  sections.clear();
  for (const auto &f : made) {
    if (!f.section) continue;
    const std::string name = fixid + "_CSPH_" + f.section;
    auto s = sections.begin();
    while (s != sections.end() && s->name != name) ++s;
    if (s == sections.end()) s = sections.insert(s, Section{name, {}, 0});
    s->fields.push_back(f);
    s->nvalues += f.cols ? f.cols : 1;
    if (s->nvalues > MAXVALUES)
      error->all(FLERR, "CSPH data file section {} would have {} values a line (at most {})",
                 name, s->nvalues, MAXVALUES);
  }
}

std::string DataSections::read_data_keywords(const std::string &fixid, const char *header) const
{
  std::string out;
  for (const auto &s : sections) {
    out += fmt::format(" fix {} {} {}", fixid, header, s.name);
    header = "NULL";
  }
  return out;
}

void DataSections::size(int m, int &nx, int &ny) const
{
  nx = atom->nlocal;
  ny = sections[m].nvalues + 1;
}

void DataSections::pack(int m, double **buf) const
{
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; i++) buf[i][0] = ubuf(atom->tag[i]).d;
  int icol = 1, flag, cols;
  for (const auto &f : sections[m].fields) {
    const int index = atom->find_custom(f.name.c_str(), flag, cols);
    if (f.cols) {
      double **a = atom->darray[index];
      for (int i = 0; i < nlocal; i++)
        for (int k = 0; k < f.cols; k++) buf[i][icol + k] = a[i][k];
      icol += f.cols;
    } else {
      const double *a = atom->dvector[index];
      for (int i = 0; i < nlocal; i++) buf[i][icol] = a[i];
      icol++;
    }
  }
}

void DataSections::keyword(int m, FILE *fp) const
{
  // the column hint as the comment, as fix property/atom writes it
  std::string line = fmt::format("\n{} #", sections[m].name);
  for (const auto &f : sections[m].fields) line += " d_" + f.name;
  fmt::print(fp, "{}\n\n", line);
}

void DataSections::write(int m, FILE *fp, int n, double **buf) const
{
  const int ny = sections[m].nvalues + 1;
  for (int i = 0; i < n; i++) {
    std::string line = fmt::format("{}", (tagint) ubuf(buf[i][0]).i);
    for (int k = 1; k < ny; k++) line += fmt::format(" {}", buf[i][k]);
    fmt::print(fp, "{}\n", line);
  }
}

bool DataSections::read(const char *keyword, int n, char *buf, tagint id_offset) const
{
  auto s = sections.begin();
  while (s != sections.end() && s->name != keyword) ++s;
  if (s == sections.end()) return false;

  std::vector<std::pair<int, int>> where;    // index, cols
  int flag, cols;
  for (const auto &f : s->fields) where.emplace_back(atom->find_custom(f.name.c_str(), flag, cols), f.cols);

  const bool mapflag = atom->map_style == Atom::MAP_NONE;
  if (mapflag) {
    atom->map_init();
    atom->map_set();
  }
  const tagint map_tag_max = atom->map_tag_max;
  for (int i = 0; i < n; i++) {
    char *next = strchr(buf, '\n');
    if (!next) error->all(FLERR, "Unexpected end of file while reading data section {}", keyword);
    *next = '\0';
    try {
      ValueTokenizer values(buf);
      if ((int) values.count() != s->nvalues + 1)
        error->all(FLERR, "Incorrect format in {} section of data file: {}\nexpected {} "
                   "parameters and got {}", keyword, utils::trim(buf), s->nvalues + 1,
                   values.count());
      const tagint itag = values.next_tagint() + id_offset;
      if (itag <= 0 || itag > map_tag_max)
        error->all(FLERR, "Invalid atom ID {} in {} section of data file", itag, keyword);
      const int j = atom->map(itag);
      if (j >= 0 && j < atom->nlocal)
        for (const auto &w : where) {
          if (w.second)
            for (int k = 0; k < w.second; k++) atom->darray[w.first][j][k] = values.next_double();
          else
            atom->dvector[w.first][j] = values.next_double();
        }
    } catch (TokenizerException &e) {
      error->all(FLERR, "Invalid format in {} section of data file '{}': {}", keyword, buf,
                 e.what());
    }
    buf = next + 1;
  }
  if (mapflag) {
    atom->map_delete();
    atom->map_style = Atom::MAP_NONE;
  }
  return true;
}

/* ---------------------------------------------------------------------- */

void FixCSPHFields::set_data_sections(const std::vector<FieldSpec> &made)
{
  data.set(id, made);
  wd_section = data.count();
}

void FixCSPHFields::read_data_section(char *keyword, int n, char *buf, tagint id_offset)
{
  if (!data.read(keyword, n, buf, id_offset))
    error->all(FLERR, "Fix {} {} has no data file section {} (its sections:{})", style, id,
               keyword, data.read_data_keywords(id));
}
