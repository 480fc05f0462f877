#include "vic/designer/schedule_family.h"

#include <cmath>

#include "vic/check.h"
#include "vic/format_number.h"

namespace vic::design {
namespace {

const char* const kMatrix[3] = {"H", "D", "K"};
const char* const kBoundField[3] = {"bounds.H_kg", "bounds.D_N_s_per_m", "bounds.K_N_per_m"};
const char* const kUnit[3] = {"kg", "N s/m", "N/m"};

}  // namespace

ScheduleFamily::ScheduleFamily(const ScheduleFamilyOptions& options, const DesignBounds& bounds,
                               double omega_rad_per_s)
    : options_(options), bounds_(bounds), omega_(omega_rad_per_s) {
  std::string why;
  VIC_THROW_UNLESS(IsValidFamily(options, bounds, &why), why);
  VIC_THROW_UNLESS(std::isfinite(omega_rad_per_s) && omega_rad_per_s > 0.0,
                   "omega_rad_per_s = " << omega_rad_per_s << ", expected finite and > 0");
  range_[0] = bounds.H_kg;
  range_[1] = bounds.D_N_s_per_m;
  range_[2] = bounds.K_N_per_m;
  entries_ = {{0, 0}, {1, 1}, {2, 2}};
  if (options.structure == MatrixStructure::kFull) {
    entries_.push_back({0, 1});
    entries_.push_back({0, 2});
    entries_.push_back({1, 2});
  }
  auto entry_name = [](const Entry& e) {
    return std::to_string(e.i + 1) + std::to_string(e.j + 1);
  };
  auto add = [&](const std::string& name, double lo, double hi, bool harmonic = false) {
    names_.push_back(name);
    lower_.push_back(lo);
    upper_.push_back(hi);
    harmonic_.push_back(harmonic);
  };
  const double c = bounds.max_relative_coupling, h = bounds.max_relative_harmonic;
  for (int m = 0; m < 3; ++m) {
    for (int i = 0; i < 3; ++i)
      add(std::string(kMatrix[m]) + "0_" + entry_name(entries_[i]), 0.0, 1.0);
    for (std::size_t q = 3; q < entries_.size(); ++q)
      add(std::string(kMatrix[m]) + "0_" + entry_name(entries_[q]), -c, c);
    for (int k = 1; k <= options.harmonics; ++k) {
      for (const Entry& e : entries_)
        add(std::string(kMatrix[m]) + "c" + std::to_string(k) + "_" + entry_name(e), -h, h, true);
      for (const Entry& e : entries_)
        add(std::string(kMatrix[m]) + "s" + std::to_string(k) + "_" + entry_name(e), -h, h, true);
    }
  }
  add("alpha", 0.0, 1.0);
  schedule_size_ = static_cast<int>(lower_.size());
  if (options.switched) {
    for (int i = 0; i < schedule_size_; ++i) {
      names_.push_back("stance." + names_[i]);
      lower_.push_back(lower_[i]);
      upper_.push_back(upper_[i]);
      harmonic_.push_back(harmonic_[i]);
      names_[i] = "swing." + names_[i];
    }
  }
}

std::string ScheduleFamily::BoundDescription(int variable, bool upper) const {
  std::string name = names_[variable];
  const std::size_t dot = name.find('.');
  if (dot != std::string::npos) name = name.substr(dot + 1);
  if (name == "alpha") {
    return std::string("bounds.alpha_per_s ") + (upper ? "upper (" : "lower (") +
           FormatNumber(upper ? bounds_.alpha_per_s.upper : bounds_.alpha_per_s.lower) + " 1/s)";
  }
  const int m = name[0] == 'H' ? 0 : name[0] == 'D' ? 1 : 2;
  if (name[1] == '0' && name[3] == name[4]) {
    return std::string(kBoundField[m]) + (upper ? " upper (" : " lower (") +
           FormatNumber(upper ? range_[m].upper : range_[m].lower) + " " + kUnit[m] + ") on " +
           name;
  }
  if (name[1] == '0') {
    return std::string("bounds.max_relative_coupling (") +
           FormatNumber(bounds_.max_relative_coupling) + ") on " + name;
  }
  return std::string("bounds.max_relative_harmonic (") +
         FormatNumber(bounds_.max_relative_harmonic) + ") on " + name;
}

bool ScheduleFamily::Encode(const ImpedanceSchedule& s, std::vector<double>* x,
                            std::string* why) const {
  return options_.switched ? EncodeSwitched(s, s, x, why) : EncodeOne(s, x, why);
}

bool ScheduleFamily::EncodeSwitched(const ImpedanceSchedule& swing, const ImpedanceSchedule& stance,
                                    std::vector<double>* x, std::string* why) const {
  std::vector<double> a, b;
  if (!EncodeOne(swing, &a, why) || !EncodeOne(stance, &b, why)) return false;
  a.insert(a.end(), b.begin(), b.end());
  *x = a;
  return true;
}

bool ScheduleFamily::EncodeOne(const ImpedanceSchedule& s, std::vector<double>* x,
                               std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (std::abs(s.omega_rad_per_s - omega_) > 1e-12 * omega_)
    return fail("its base frequency " + FormatNumber(s.omega_rad_per_s) +
                " rad/s is not the family's " + FormatNumber(omega_) +
                " rad/s (2 pi / gait period)");
  const FourierMatrixSeries<double>* series[3] = {&s.H, &s.D, &s.K};
  const int N = options_.harmonics;
  const double tol = 1e-9;
  std::vector<double> out;
  for (int m = 0; m < 3; ++m) {
    const FourierMatrixSeries<double>& a = *series[m];
    if (a.harmonics() > N) {
      for (int k = N; k < a.harmonics(); ++k) {
        if (!a.cos_coeff[k].isZero(0.0) || !a.sin_coeff[k].isZero(0.0))
          return fail(std::string(kMatrix[m]) + " has harmonic " + std::to_string(k + 1) +
                      ", beyond the family's " + std::to_string(N));
      }
    }
    Vector3d diagonal = a.constant.diagonal();
    const double L = std::log(range_[m].upper / range_[m].lower);
    for (int i = 0; i < 3; ++i) {
      const double u = L > 0.0 ? std::log(diagonal[i] / range_[m].lower) / L : 0.0;
      if (!(diagonal[i] > 0.0) || u < -tol || u > 1.0 + tol ||
          (L == 0.0 && std::abs(diagonal[i] - range_[m].lower) > tol * range_[m].lower))
        return fail(std::string(kMatrix[m]) + "0_" + std::to_string(i + 1) + std::to_string(i + 1) +
                    " = " + FormatNumber(diagonal[i]) + " " + kUnit[m] + " is outside " +
                    kBoundField[m]);
      out.push_back(std::min(1.0, std::max(0.0, u)));
    }
    auto relative = [&](const Matrix3d& A, const Entry& e, double limit, const std::string& name,
                        double* r) {
      const double sc = e.i == e.j ? diagonal[e.i] : std::sqrt(diagonal[e.i] * diagonal[e.j]);
      *r = A(e.i, e.j) / sc;
      if (std::abs(*r) > limit + tol) {
        if (why)
          *why = name + " = " + FormatNumber(A(e.i, e.j)) + " is beyond its relative bound " +
                 FormatNumber(limit);
        return false;
      }
      *r = std::min(limit, std::max(-limit, *r));
      return true;
    };
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        if (i != j && options_.structure == MatrixStructure::kDiagonal && a.constant(i, j) != 0.0)
          return fail(std::string(kMatrix[m]) +
                      " has off-diagonal entries; the family is diagonal");
      }
    }
    double r = 0.0;
    for (std::size_t q = 3; q < entries_.size(); ++q) {
      if (!relative(a.constant, entries_[q], bounds_.max_relative_coupling,
                    std::string(kMatrix[m]) + "0 entry", &r))
        return false;
      out.push_back(r);
    }
    for (int k = 0; k < N; ++k) {
      const Matrix3d C = k < a.harmonics() ? a.cos_coeff[k] : Matrix3d::Zero();
      const Matrix3d S = k < a.harmonics() ? a.sin_coeff[k] : Matrix3d::Zero();
      for (const Matrix3d* A : {&C, &S}) {
        if (options_.structure == MatrixStructure::kDiagonal && !A->isDiagonal(0.0))
          return fail(std::string(kMatrix[m]) +
                      " has off-diagonal harmonics; the family is diagonal");
        for (const Entry& e : entries_) {
          if (!relative(*A, e, bounds_.max_relative_harmonic,
                        std::string(kMatrix[m]) + " harmonic " + std::to_string(k + 1), &r))
            return false;
          out.push_back(r);
        }
      }
    }
  }
  const double La = std::log(bounds_.alpha_per_s.upper / bounds_.alpha_per_s.lower);
  const double ua = La > 0.0 ? std::log(s.alpha / bounds_.alpha_per_s.lower) / La : 0.0;
  if (!(s.alpha > 0.0) || ua < -tol || ua > 1.0 + tol)
    return fail("alpha = " + FormatNumber(s.alpha) + " 1/s is outside bounds.alpha_per_s");
  out.push_back(std::min(1.0, std::max(0.0, ua)));
  *x = out;
  return true;
}

}  // namespace vic::design
