/* hygrobond LAMMPS plugin. GPL-2.0 (see ../LICENSE). See fix_hygrobond_create.h. */
#include "fix_hygrobond_create.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "update.h"
#include "utils.h"

#include "bond_hygrobond.h"
#include "hygrobond.h"
#include "hygrobond_law.h"

#include <cmath>
#include <cstring>
#include <string>
#include <unordered_map>
#include <vector>

using namespace LAMMPS_NS;
using namespace FixConst;
namespace hb = hygrobond;

FixHygrobondCreate::FixHygrobondCreate(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), sizer(nullptr), two(nullptr), range_over_dp(0.05),
    youngs_modulus(-1.0), kn_override(0.0), kt_override(0.0), d_ref(0.0), btype(1), done(false),
    file(nullptr)
{
  scalar_flag = 1;    // d_ref (m)
  global_freq = 1;
  extscalar = 0;
  if (narg == 5 && std::strcmp(arg[3], "file") == 0) {
    file = utils::strdup(arg[4]);
    return;
  }
  HbBondInputs in;
  std::memset(&in, 0, sizeof(in));
  in.saturation = in.porosity = in.storage_time_h = in.t63_h = -1.0;
  in.solubility = 1.0;
  in.solubility_source = HB_SOLUBILITY_GIVEN;
  in.method = HB_METHOD_CUBIC;
  in.validity = HB_VALIDITY_STRICT;
  unsigned geometry = HB_GEOMETRY_TOROID;
  for (int k = 3; k < narg; k += 2) {
    if (k + 1 >= narg) error->all(FLERR, "fix hygrobond/create: keyword {} needs a value", arg[k]);
    const std::string key = arg[k];
    const char *val = arg[k + 1];
    auto num = [&]() { return utils::numeric(FLERR, val, false, lmp); };
    if (key == "saturation") in.saturation = num();
    else if (key == "porosity") in.porosity = num();
    else if (key == "contact_angle_deg") in.contact_angle_deg = num();
    else if (key == "storage_time_h") in.storage_time_h = num();
    else if (key == "t63_h") in.t63_h = num();
    else if (key == "solubility") {
      in.solubility = num();
      in.solubility_source = HB_SOLUBILITY_GIVEN;
    } else if (key == "temperature_c") {
      in.temperature_c = num();
      in.solubility_source = HB_SOLUBILITY_UREA_AT_TEMPERATURE;
    } else if (key == "method") {
      if (std::strcmp(val, "cubic") == 0) in.method = HB_METHOD_CUBIC;
      else if (std::strcmp(val, "exact") == 0) in.method = HB_METHOD_EXACT;
      else error->all(FLERR, "fix hygrobond/create: method cubic or exact, not {}", val);
    } else if (key == "validity") {
      if (std::strcmp(val, "strict") == 0) in.validity = HB_VALIDITY_STRICT;
      else if (std::strcmp(val, "permissive") == 0) in.validity = HB_VALIDITY_PERMISSIVE;
      else error->all(FLERR, "fix hygrobond/create: validity strict or permissive, not {}", val);
    } else if (key == "geometry") {
      if (std::strcmp(val, "toroid") == 0) geometry = HB_GEOMETRY_TOROID;
      else if (std::strcmp(val, "laplace-young") == 0) geometry = HB_GEOMETRY_LAPLACE_YOUNG;
      else error->all(FLERR, "fix hygrobond/create: geometry toroid or laplace-young, not {}", val);
    } else if (key == "reference_diameter_m") {
      d_ref = num();
      if (!(d_ref > 0.0 && std::isfinite(d_ref)))
        error->all(FLERR, "fix hygrobond/create: reference_diameter_m {} must be > 0", val);
    } else if (key == "range_over_dp") range_over_dp = num();
    else if (key == "youngs_modulus_pa") youngs_modulus = num();
    else if (key == "kn_per_area") kn_override = num();
    else if (key == "kt_per_area") kt_override = num();
    else if (key == "bond_type") btype = utils::inumeric(FLERR, val, false, lmp);
    else error->all(FLERR, "fix hygrobond/create: unknown keyword {}", key);
  }
  if (in.saturation < 0 || in.porosity < 0 || in.storage_time_h < 0 || in.t63_h < 0 ||
      youngs_modulus <= 0)
    error->all(FLERR, "fix hygrobond/create needs saturation, porosity, storage_time_h, t63_h "
                      "and youngs_modulus_pa");
  if (!(range_over_dp >= 0.0)) error->all(FLERR, "fix hygrobond/create: range_over_dp >= 0");
  HbError err;
  // Under Laplace-Young no pair takes the paper's route; its sizer is the exact toroid
  // (valid at any contact angle), as BondingPlan::new.
  if (geometry == HB_GEOMETRY_LAPLACE_YOUNG) in.method = HB_METHOD_EXACT;
  if (hb_bond_sizer_new(&in, &sizer, &err) != 0)
    error->all(FLERR, "fix hygrobond/create: {}", err.message);
  double solubility = in.solubility;
  if (in.solubility_source == HB_SOLUBILITY_UREA_AT_TEMPERATURE &&
      hb_solubility(in.temperature_c, &solubility, &err) != 0)
    error->all(FLERR, "fix hygrobond/create: {}", err.message);
  two = new HbTwoSphereInputs;
  std::memset(two, 0, sizeof(*two));
  two->saturation = in.saturation;
  two->porosity = in.porosity;
  two->contact_angle_deg = in.contact_angle_deg;
  two->storage_time_h = in.storage_time_h;
  two->t63_h = in.t63_h;
  two->solubility = solubility;
  two->reference_diameter_m = d_ref;    // 0: the group's Sauter mean, set in create()
  two->geometry = geometry;
  two->validity = in.validity;
}

double FixHygrobondCreate::compute_scalar() { return d_ref; }

FixHygrobondCreate::~FixHygrobondCreate()
{
  hb_bond_sizer_free(sizer);
  delete two;
  delete[] file;
}

int FixHygrobondCreate::setmask() { return PRE_FORCE; }

void FixHygrobondCreate::setup_pre_force(int)
{
  if (done) return;
  if (file)
    load_file();
  else
    create();
  done = true;
}

void FixHygrobondCreate::load_file()
{
  int flag, cols;
  const int index = atom->find_custom(BondHygrobond::ARRAY, flag, cols);
  if (index < 0 || flag != 1 || cols < BondHygrobond::COUNTS + hb::NV * atom->bond_per_atom)
    error->all(FLERR, "fix hygrobond/create needs d2_{} of {} columns (see bond_style hygrobond)",
               BondHygrobond::ARRAY, BondHygrobond::COUNTS + hb::NV * atom->bond_per_atom);
  // rank 0 reads the file, every rank takes the lines of its own atoms
  std::vector<double> rows;
  long n = 0;
  if (comm->me == 0) {
    FILE *fp = fopen(file, "r");
    if (!fp) error->one(FLERR, "fix hygrobond/create: cannot open {}", file);
    char line[512];
    while (fgets(line, sizeof(line), fp)) {
      if (line[0] == '#' || line[0] == '\n') continue;
      double a, b, r, kn, kt;
      if (sscanf(line, "%lf %lf %lf %lf %lf", &a, &b, &r, &kn, &kt) != 5)
        error->one(FLERR, "fix hygrobond/create: bad line in {}: {}", file, line);
      rows.insert(rows.end(), {a, b, r, kn, kt});
      n++;
    }
    fclose(fp);
  }
  MPI_Bcast(&n, 1, MPI_LONG, 0, world);
  rows.resize(5 * n);
  MPI_Bcast(rows.data(), 5 * n, MPI_DOUBLE, 0, world);
  double **store = atom->darray[index];
  bigint found = 0;
  for (long k = 0; k < n; k++) {
    const double *r = &rows[5 * k];
    const int i = atom->map((tagint) r[0]);
    if (i < 0 || i >= atom->nlocal) continue;
    int m = 0;
    while (m < atom->num_bond[i] && atom->bond_atom[i][m] != (tagint) r[1]) m++;
    if (m == atom->num_bond[i])
      error->one(FLERR, "fix hygrobond/create: {} lists bond {} {}, not in the data file", file,
                 (tagint) r[0], (tagint) r[1]);
    double *s = store[i] + BondHygrobond::COUNTS + hb::NV * m;
    for (int q = 0; q < hb::NV; q++) s[q] = 0.0;
    s[hb::RADIUS] = r[2];
    s[hb::KN] = r[3];
    s[hb::KS] = r[4];
    found++;
  }
  bigint found_all;
  MPI_Allreduce(&found, &found_all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (found_all != n || found_all != atom->nbonds)
    error->all(FLERR, "fix hygrobond/create: {} bonds in {}, {} placed, {} in the data file", n,
               file, found_all, atom->nbonds);
  if (comm->me == 0)
    utils::logmesg(lmp, "hygrobond/create: {} bond radii and stiffnesses from {}\n", found_all, file);
}

void FixHygrobondCreate::create()
{
  if (btype < 1 || btype > atom->nbondtypes)
    error->all(FLERR, "fix hygrobond/create: bond_type {} out of range", btype);
  int flag, cols;
  const int index = atom->find_custom(BondHygrobond::ARRAY, flag, cols);
  const int bpa = atom->bond_per_atom;
  if (index < 0 || flag != 1 || cols < BondHygrobond::COUNTS + hb::NV * bpa)
    error->all(FLERR, "fix hygrobond/create needs d2_{} of {} columns (see bond_style hygrobond)",
               BondHygrobond::ARRAY, BondHygrobond::COUNTS + hb::NV * bpa);
  double **x = atom->x;
  double *radius = atom->radius;
  int *mask = atom->mask;
  tagint *tag = atom->tag;
  const int nlocal = atom->nlocal, nall = atom->nlocal + atom->nghost;

  // Cells of edge (1 + range) 2 r_max over the owned and ghost atoms of the group.
  double rmax = 0.0;
  for (int i = 0; i < nall; i++)
    if (mask[i] & groupbit) rmax = std::fmax(rmax, radius[i]);
  double rmax_all;
  MPI_Allreduce(&rmax, &rmax_all, 1, MPI_DOUBLE, MPI_MAX, world);
  // d_ref: the group's Sauter mean over the owned atoms, as BondingPlan::reference_diameter
  if (d_ref <= 0.0) {
    double lo = INFINITY, hi = 0.0, s[2] = {0.0, 0.0}, s_all[2];
    for (int i = 0; i < nlocal; i++)
      if (mask[i] & groupbit) {
        const double r = radius[i];
        lo = std::fmin(lo, r);
        hi = std::fmax(hi, r);
        s[0] += r * r * r;
        s[1] += r * r;
      }
    double lo_all, hi_all;
    MPI_Allreduce(&lo, &lo_all, 1, MPI_DOUBLE, MPI_MIN, world);
    MPI_Allreduce(&hi, &hi_all, 1, MPI_DOUBLE, MPI_MAX, world);
    MPI_Allreduce(s, s_all, 2, MPI_DOUBLE, MPI_SUM, world);
    if (!(hi_all > 0.0)) error->all(FLERR, "fix hygrobond/create: no atoms of positive radius");
    d_ref = lo_all == hi_all ? 2.0 * hi_all : 2.0 * s_all[0] / s_all[1];
  }
  two->reference_diameter_m = d_ref;
  const bool toroid = two->geometry == HB_GEOMETRY_TOROID;
  const double reach = (1.0 + range_over_dp) * 2.0 * rmax_all;
  if (reach > comm->get_comm_cutoff())
    error->all(FLERR, "fix hygrobond/create: the bond reach {} exceeds the ghost cutoff {}: "
                      "comm_modify cutoff", reach, comm->get_comm_cutoff());
  if (reach <= 0.0) return;
  auto cell_of = [&](const double *p, long c[3]) {
    for (int k = 0; k < 3; k++) c[k] = (long) std::floor(p[k] / reach);
  };
  auto key = [](long a, long b, long c) {
    return (unsigned long long) ((a & 0x1fffff) | ((b & 0x1fffff) << 21) | ((c & 0x1fffff) << 42));
  };
  std::unordered_map<unsigned long long, std::vector<int>> cells;
  for (int i = 0; i < nall; i++) {
    if (!(mask[i] & groupbit)) continue;
    long c[3];
    cell_of(x[i], c);
    cells[key(c[0], c[1], c[2])].push_back(i);
  }

  double **store = atom->darray[index];
  int *num_bond = atom->num_bond;
  int **bond_type = atom->bond_type;
  tagint **bond_atom = atom->bond_atom;
  bigint created = 0;
  double liquid = 0.0;
  HbError err;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    long c[3];
    cell_of(x[i], c);
    for (long a = c[0] - 1; a <= c[0] + 1; a++)
      for (long b = c[1] - 1; b <= c[1] + 1; b++)
        for (long e = c[2] - 1; e <= c[2] + 1; e++) {
          auto it = cells.find(key(a, b, e));
          if (it == cells.end()) continue;
          for (int j : it->second) {
            if (tag[j] <= tag[i]) continue;    // each pair once, stored at the lower ID
            if (domain->closest_image(i, j) != j) continue;    // the nearest image only
            bool exists = false;
            for (int m = 0; m < num_bond[i]; m++) exists |= bond_atom[i][m] == tag[j];
            if (exists) continue;
            const double ri = radius[i], rj = radius[j];
            const double dx = x[j][0] - x[i][0], dy = x[j][1] - x[i][1], dz = x[j][2] - x[i][2];
            const double gap = std::sqrt(dx * dx + dy * dy + dz * dz) - ri - rj;
            double rb, kn = kn_override, kt = kt_override, volume;
            if (toroid && ri == rj && 2.0 * ri == d_ref) {
              // the paper's route: the equal-sphere sizer on gap/dp
              const double sum = ri + rj, diff = ri - rj;
              const double dp = sum - diff * diff / sum;
              if (gap > range_over_dp * dp) continue;
              HbPairBond pb;
              if (hb_bond_sizer_pair(sizer, gap / dp, &pb, &err) != 0)
                error->one(FLERR, "fix hygrobond/create: atoms {} {}: {}", tag[i], tag[j],
                           err.message);
              if (!pb.bridge) continue;
              rb = pb.bond_radius_over_dp * dp;
              if (rb <= 0.0) continue;    // t_storage = 0: no solid yet
              if (kn <= 0.0 && hb_normal_stiffness_per_area(youngs_modulus, dp, &kn, &err) != 0)
                error->one(FLERR, "fix hygrobond/create: {}", err.message);
              volume = pb.liquid_volume_over_dp3 * dp * dp * dp;
            } else {
              // the two-sphere route (unequal, or Laplace-Young): range over the larger diameter
              if (gap > range_over_dp * 2.0 * std::fmax(ri, rj)) continue;
              HbTwoSphereBond tb;
              if (hb_two_sphere_bond(two, ri, rj, gap, &tb, &err) != 0)
                error->one(FLERR, "fix hygrobond/create: atoms {} {}: {}", tag[i], tag[j],
                           err.message);
              if (!tb.bridge) continue;
              rb = tb.bond_radius_m;
              if (rb <= 0.0) continue;
              if (kn <= 0.0 && hb_normal_stiffness_per_area(youngs_modulus, ri + rj, &kn, &err) != 0)
                error->one(FLERR, "fix hygrobond/create: {}", err.message);
              volume = tb.liquid_volume_m3;
            }
            if (kt <= 0.0 && hb_shear_stiffness_per_area(youngs_modulus, rb, &kt, &err) != 0)
              error->one(FLERR, "fix hygrobond/create: {}", err.message);
            const int m = num_bond[i];
            if (m >= atom->bond_per_atom)
              error->one(FLERR, "fix hygrobond/create: atom {} needs more than {} bonds: "
                                "extra/bond/per/atom", tag[i], atom->bond_per_atom);
            bond_type[i][m] = btype;
            bond_atom[i][m] = tag[j];
            num_bond[i]++;
            double *s = store[i] + BondHygrobond::COUNTS + hb::NV * m;
            for (int k = 0; k < hb::NV; k++) s[k] = 0.0;
            s[hb::RADIUS] = rb;
            s[hb::KN] = kn;
            s[hb::KS] = kt;
            created++;
            liquid += volume;
          }
        }
  }
  bigint created_all;
  double liquid_all;
  MPI_Allreduce(&created, &created_all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  MPI_Allreduce(&liquid, &liquid_all, 1, MPI_DOUBLE, MPI_SUM, world);
  atom->nbonds += created_all;
  if (comm->me == 0)
    utils::logmesg(lmp, "hygrobond/create: {} bonds, liquid volume {:.6e} m^3, d_ref {} m\n",
                   created_all, liquid_all, d_ref);
}
