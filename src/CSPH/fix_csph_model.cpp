/* ----------------------------------------------------------------------
   CSPH & VD3 - LAMMPS plugins for shock physics
   Copyright (2026) CSPH & VD3 contributors.
   This software is distributed under the GNU General Public License
   version 2 (GPL-2.0), the license of LAMMPS.
------------------------------------------------------------------------- */

#include "fix_csph_model.h"

#include "atom.h"
#include "comm.h"
#include "csph_fields.h"
#include "error.h"
#include "modify.h"
#include "platform.h"
#include "tokenizer.h"
#include "update.h"
#include "utils.h"

#include <cstdio>
#include <cstring>

using namespace LAMMPS_NS;

FixCSPHModel::FixCSPHModel(LAMMPS *lmp, int narg, char **arg) :
    FixCSPHFields(lmp, narg, arg), offset(4), nargs(narg)
{
  if (narg < 5) utils::missing_cmd_args(FLERR, std::string("fix ") + style, error);
  if (!atom->ntypes) error->all(FLERR, "Fix {} requires atom types to be defined", style);
  utils::bounds(FLERR, arg[3], 1, atom->ntypes, tlo, thi, error);
  if (strcmp(arg[4], "file") == 0) {
    if (narg != 7) error->all(FLERR, "Fix {} file needs: file <filename> <entry>", style);
    file = arg[5];
    entry = arg[6];
    words = read_entry(6);
    source = fmt::format("{} entry {}", file, entry);
    offset = -1;
  } else {
    for (int i = 4; i < narg; i++) words.emplace_back(arg[i]);
    source = "command line";
  }
}

FixCSPHModel::~FixCSPHModel()
{
  if (!id_fields.empty() && modify->nfix) modify->delete_fix(id_fields);
}

void FixCSPHModel::log_model(const char *what, const std::string &name) const
{
  if (comm->me == 0)
    utils::logmesg(lmp, "CSPH: types {}*{} use {} {} ({})\n", tlo, thi, what, name, source);
}

void FixCSPHModel::parse_error(int iword, const std::string &msg)
{
  const std::string word = iword < (int) words.size() ? words[iword] : "";
  if (offset < 0)
    error->all(FLERR, "Fix {}: malformed entry {} in file {}: {} (word '{}')", style, entry, file,
               msg, word);
  if (offset + iword >= nargs) error->all(FLERR, "Fix {}: {}", style, msg);
  error->all(FLERR, offset + iword, "Fix {}: {}", style, msg);
}

void FixCSPHModel::unexpected_word(int iword)
{
  if (offset < 0)
    error->all(FLERR, "Fix {}: malformed entry {} in file {}: unexpected word '{}'", style, entry,
               file, words[iword]);
  error->all(FLERR, offset + iword, "Unknown fix {} keyword: {}", style, words[iword]);
}

/* ----------------------------------------------------------------------
   the per-atom fields the model declares (the history of a solid), made with this fix, so
   that only the models in use have fields; none for the fluid equations of state
------------------------------------------------------------------------- */

void FixCSPHModel::post_constructor()
{
  const auto fields = submodel()->fields();
  if (fields.empty()) return;
  const std::string fid = std::string(id) + "_CSPH_FIELDS";
  const auto made = CSPH::add_fields(lmp, fid, fields);
  if (made.empty()) return;
  id_fields = fid;
  set_data_sections(made);
}

/* ----------------------------------------------------------------------
   one entry of a CSPH material file: "NAME model params... # citation"
   the file must carry a UNITS: tag equal to the current unit style
------------------------------------------------------------------------- */

std::vector<std::string> FixCSPHModel::read_entry(int iarg)
{
  std::string line, msg;
  if (comm->me == 0) {
    std::string path = utils::get_potential_file_path(file);
    if (path.empty()) {
      // fall back to the package's potentials/ folder (set by CMakeLists.txt)
      const std::string alt = std::string(CSPH_POTENTIALS_DIR) + "/" + file;
      if (platform::file_is_readable(alt)) path = alt;
    }
    if (path.empty()) {
      msg = fmt::format("Cannot open CSPH material file {} (searched ., $LAMMPS_POTENTIALS and "
                        "the package's potentials/)", file);
    } else {
      const std::string units = utils::get_potential_units(path, "CSPH material");
      if (units.empty())
        msg = fmt::format("CSPH material file {} has no UNITS: tag on its first line", file);
      else if (units != update->unit_style)
        msg = fmt::format("CSPH material file {} requires {} units but {} units are in use", file,
                          units, update->unit_style);
      else {
        FILE *fp = fopen(path.c_str(), "r");
        char buf[1024];
        while (fp && fgets(buf, sizeof(buf), fp)) {
          std::string l = utils::trim_comment(buf);
          ValueTokenizer tok(l);
          if (tok.has_next() && tok.next_string() == entry) {
            line = l;
            break;
          }
        }
        if (fp) fclose(fp);
        if (line.empty()) msg = fmt::format("CSPH material file {} has no entry {}", file, entry);
      }
    }
  }
  int ok = msg.empty();
  MPI_Bcast(&ok, 1, MPI_INT, 0, world);
  if (!ok) {
    if (comm->me == 0) error->one(FLERR, iarg, "{}", msg);
    error->all(FLERR, "CSPH material file error");
  }
  int n = line.size();
  MPI_Bcast(&n, 1, MPI_INT, 0, world);
  line.resize(n);
  MPI_Bcast(line.data(), n, MPI_CHAR, 0, world);
  auto w = utils::split_words(line);
  w.erase(w.begin());    // the entry name
  return w;
}
