// The hygrobond C ABI from C++: a small RAII wrapper (the sizer freed by its
// destructor, errors as exceptions), one two-sphere pair and a loop over a
// packing's gaps. Same commands and output as bond_example.c:
//
//   bond_example_cpp pair S EPS GAP T_H T63_H [DELTA_DEG [cubic|exact [strict|permissive]]]
//   bond_example_cpp packing DIR
//
// Build (docs/embedding.md): g++ -std=c++17 -O2 -ffp-contract=off -Icapi/include
//   capi/examples/bond_example.cpp -Ltarget/release -lhygrobond_c -o bond_example_cpp
#include "hygrobond.h"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace hygrobond {

struct Error : std::runtime_error {
    HbError detail;
    explicit Error(const HbError &e) : std::runtime_error(e.message), detail(e) {}
};

inline void check(HbStatus s, const HbError &e) {
    if (s != HB_OK) throw Error(e);
}

// One bulk state, sized once; pair() and bond_radii() are the per-pair calls.
class Sizer {
  public:
    explicit Sizer(const HbBondInputs &in) {
        HbError e;
        HbBondSizer *raw = nullptr;
        check(hb_bond_sizer_new(&in, &raw, &e), e);
        ptr_.reset(raw);
    }
    HbSizerInfo info() const {
        HbSizerInfo out;
        HbError e;
        check(hb_bond_sizer_info(ptr_.get(), &out, &e), e);
        return out;
    }
    HbPairBond pair(double gap_ratio) const {
        HbPairBond out;
        HbError e;
        check(hb_bond_sizer_pair(ptr_.get(), gap_ratio, &out, &e), e);
        return out;
    }
    std::vector<double> bond_radii(const std::vector<double> &gap_ratios) const {
        std::vector<double> out(gap_ratios.size());
        HbError e;
        check(hb_bond_sizer_bond_radii(ptr_.get(), gap_ratios.data(), gap_ratios.size(), out.data(), &e), e);
        return out;
    }

  private:
    struct Free {
        void operator()(HbBondSizer *s) const { hb_bond_sizer_free(s); }
    };
    std::unique_ptr<HbBondSizer, Free> ptr_;
};

}  // namespace hygrobond

static void number(const char *key, double v) { std::printf("%s %.17g\n", key, v); }

static HbBondInputs defaults() {
    HbBondInputs in{};
    in.solubility = 1.0;  // equation (13)
    in.solubility_source = HB_SOLUBILITY_GIVEN;
    in.method = HB_METHOD_CUBIC;
    in.validity = HB_VALIDITY_STRICT;
    return in;
}

static int pair(int argc, char **argv) {
    if (argc < 7) throw std::invalid_argument("usage: bond_example_cpp pair S EPS GAP T_H T63_H [DELTA_DEG [cubic|exact [strict|permissive]]]");
    HbBondInputs in = defaults();
    in.saturation = std::strtod(argv[2], nullptr);
    in.porosity = std::strtod(argv[3], nullptr);
    const double gap = std::strtod(argv[4], nullptr);
    in.storage_time_h = std::strtod(argv[5], nullptr);
    in.t63_h = std::strtod(argv[6], nullptr);
    in.contact_angle_deg = argc > 7 ? std::strtod(argv[7], nullptr) : 0.0;
    if (argc > 8 && std::strcmp(argv[8], "exact") == 0) in.method = HB_METHOD_EXACT;
    if (argc > 9 && std::strcmp(argv[9], "permissive") == 0) in.validity = HB_VALIDITY_PERMISSIVE;
    const hygrobond::Sizer sizer(in);
    const HbSizerInfo info = sizer.info();
    const HbPairBond p = sizer.pair(gap);
    number("f_pk", info.f_pk);
    number("mean_filling_angle_deg", info.mean_filling_angle_deg);
    number("rupture_gap_ratio", info.rupture_gap_ratio);
    number("solubility", info.solubility);
    number("crystallisation_progress", info.crystallisation_progress);
    std::printf("bridge %s\n", p.bridge ? "true" : "false");
    if (p.bridge) {
        number("filling_angle_deg", p.filling_angle_deg);
        number("liquid_bridge_radius_over_dp", p.liquid_bridge_radius_over_dp);
        number("bond_radius_over_dp", p.bond_radius_over_dp);
    } else {
        std::printf("filling_angle_deg null\nliquid_bridge_radius_over_dp null\nbond_radius_over_dp null\n");
    }
    std::printf("extrapolated %s\n", info.extrapolated ? "true" : "false");
    return 0;
}

static std::vector<std::vector<std::string>> csv_rows(const std::string &path) {
    std::ifstream f(path);
    if (!f) throw std::runtime_error("cannot open " + path);
    std::vector<std::vector<std::string>> rows;
    std::string line;
    std::getline(f, line);  // header
    while (std::getline(f, line)) {
        std::vector<std::string> cells;
        std::stringstream ss(line);
        std::string cell;
        while (std::getline(ss, cell, ',')) cells.push_back(cell);
        rows.push_back(cells);
    }
    return rows;
}

static int packing(const std::string &dir) {
    std::ifstream toml(dir + "/export.toml");
    if (!toml) throw std::runtime_error("cannot open " + dir + "/export.toml");
    double porosity = -1.0;
    for (std::string line; std::getline(toml, line);)
        if (line.rfind("porosity = ", 0) == 0) porosity = std::strtod(line.c_str() + 11, nullptr);
    std::vector<double> radius;
    for (const auto &r : csv_rows(dir + "/particles.csv")) {
        const std::size_t id = std::stoul(r.at(0));
        if (radius.size() <= id) radius.resize(id + 1);
        radius[id] = std::strtod(r.at(4).c_str(), nullptr);
    }
    std::vector<double> gap_ratio, dp, expected;
    for (const auto &r : csv_rows(dir + "/bonds.csv")) {
        const double ri = radius.at(std::stoul(r.at(0))), rj = radius.at(std::stoul(r.at(1)));
        const double d = 4.0 * ri * rj / (ri + rj);  // the harmonic-mean sphere, as dem/src/uct.rs
        dp.push_back(d);
        gap_ratio.push_back(std::strtod(r.at(2).c_str(), nullptr) / d);
        expected.push_back(std::strtod(r.at(3).c_str(), nullptr));
    }
    HbBondInputs in = defaults();  // the default bond model of `hygrobond uct`
    in.saturation = 0.3;
    in.porosity = porosity;
    in.storage_time_h = 12.0;
    in.t63_h = 12.0;
    const hygrobond::Sizer sizer(in);
    const std::vector<double> rb = sizer.bond_radii(gap_ratio);
    std::size_t differ = 0;
    double sum = 0.0;
    for (std::size_t k = 0; k < rb.size(); ++k) {
        const double r = rb[k] * dp[k];
        sum += r;
        if (r != expected[k]) {
            if (differ < 5) std::fprintf(stderr, "bond %zu: %.17g here, %.17g in the export\n", k, r, expected[k]);
            ++differ;
        }
    }
    std::printf("bonds %zu\nporosity %.17g\nsum_bond_radius_m %.17g\ndiffering %zu\n", rb.size(), porosity, sum, differ);
    return differ == 0 ? 0 : 1;
}

int main(int argc, char **argv) {
    try {
        if (hb_abi_version() >> 16 != HB_ABI_VERSION_MAJOR) throw std::runtime_error("ABI major version mismatch");
        if (argc >= 2 && std::strcmp(argv[1], "pair") == 0) return pair(argc, argv);
        if (argc >= 3 && std::strcmp(argv[1], "packing") == 0) return packing(argv[2]);
        std::fprintf(stderr, "usage: bond_example_cpp pair ... | bond_example_cpp packing DIR\n");
        return 2;
    } catch (const hygrobond::Error &e) {
        std::fprintf(stderr, "error %s: %s\n", hb_status_name(e.detail.status), e.what());
        return 2;
    } catch (const std::exception &e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 2;
    }
}
