/* hygrobond LAMMPS plugin. GPL-2.0 (see ../LICENSE).

   fix ID group hygrobond/create keyword value ...: the bonds at t_create. In the setup
   of the next run, every pair of the group within a_max = range_over_dp * dp gets the bond
   that the kernel sizes from the pair's own gap, through hygrobond's C ABI (libhygrobond_c),
   as hygrobond's dem::bonding::BondingPlan::bond_for: dp = 4 r_i r_j / (r_i + r_j) (written
   (r_i + r_j) - (r_i - r_j)^2 / (r_i + r_j)), R_B = (R_B/dp) dp, k_N = E/dp (18) and
   k_T = E/(2 R_B) (19) unless given. Then the fix does nothing more (unfix it).

   Unequal spheres (issue 14, docs/size-distribution.md), as BondingPlan::bond_for: the
   bulk pressure is taken at the reference diameter d_ref (keyword reference_diameter_m;
   default the group's Sauter mean 2 sum r^3 / sum r^2, exactly 2 r if all radii are
   equal). A pair of equal spheres of diameter d_ref under geometry toroid (the default)
   takes the paper's route above; every other pair (unequal, or geometry laplace-young) is
   sized by hb_two_sphere_bond: range over the larger diameter, R_B of the two-sphere
   bridge, k_N = E/(r_i + r_j), k_T = E/(2 R_B). The fix's scalar is d_ref (m).

   fix ID group hygrobond/create file FILE: the bonds are already in the data file (its
   Bonds section) and FILE gives each one's R_B, k_N, k_T, one line "atom1 atom2 R_B k_N
   k_T" per bond (hygrobond export lammps writes it): each goes into the state slot of
   that bond at atom1. (Not a data-file section: LAMMPS reads data-file lines into a
   256-character buffer, too short for a few bonds' numbers at 17 digits.) */
#ifdef FIX_CLASS
#else
#ifndef HYGROBOND_FIX_CREATE_H
#define HYGROBOND_FIX_CREATE_H

#include "fix.h"

struct HbBondSizer;
struct HbTwoSphereInputs;

namespace LAMMPS_NS {

class FixHygrobondCreate : public Fix {
 public:
  FixHygrobondCreate(class LAMMPS *, int, char **);
  ~FixHygrobondCreate() override;
  int setmask() override;
  void setup_pre_force(int) override;
  double compute_scalar() override;

 private:
  HbBondSizer *sizer;
  HbTwoSphereInputs *two;    // the two-sphere route's inputs (d_ref set in create())
  double range_over_dp, youngs_modulus, kn_override, kt_override, d_ref;
  int btype;
  bool done;
  char *file;
  void create();
  void load_file();
};

}    // namespace LAMMPS_NS

#endif
#endif
