#include "inundate/simulation/forcing/displacement_series.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "csv_cells.hpp"

namespace inundate::sim::forcing {
namespace {

using csv::parse_number;
using csv::split_cells;
using csv::trim;

// Index i of the interval [t_i, t_{i+1}] holding t (t inside the samples' range).
std::size_t interval_of(const std::vector<double>& time, double t) {
  const auto it = std::upper_bound(time.begin(), time.end(), t);
  const std::size_t i = static_cast<std::size_t>(it - time.begin());
  return std::min(i == 0 ? 0 : i - 1, time.size() - 2);
}

std::string format(double v) {
  std::ostringstream out;
  out.precision(10);
  out << v;
  return out.str();
}

}  // namespace

std::vector<double> natural_spline_moments(const std::vector<double>& t, const std::vector<double>& x) {
  const std::size_t n = t.size();
  std::vector<double> M(n, 0.0);
  if (n < 3) return M;
  // Unknowns M_1 .. M_{n-2}; sub-, main and super-diagonal a, b, c and right side r.
  const std::size_t m = n - 2;
  std::vector<double> a(m), b(m), c(m), r(m);
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t i = k + 1;
    const double h0 = t[i] - t[i - 1], h1 = t[i + 1] - t[i];
    a[k] = h0;
    b[k] = 2.0 * (h0 + h1);
    c[k] = h1;
    r[k] = 6.0 * ((x[i + 1] - x[i]) / h1 - (x[i] - x[i - 1]) / h0);
  }
  for (std::size_t k = 1; k < m; ++k) {  // forward elimination (diagonally dominant: no pivoting)
    const double w = a[k] / b[k - 1];
    b[k] -= w * c[k - 1];
    r[k] -= w * r[k - 1];
  }
  M[m] = r[m - 1] / b[m - 1];
  for (std::size_t k = m - 1; k-- > 0;) M[k + 1] = (r[k] - c[k] * M[k + 2]) / b[k];
  return M;
}

DisplacementSeries make_displacement_series(std::vector<double> time, std::vector<double> displacement,
                                            Interpolation interpolation, double start_time) {
  if (time.size() != displacement.size())
    throw std::invalid_argument("a displacement series needs as many displacements as times");
  if (time.size() < 2) throw std::invalid_argument("a displacement series needs at least 2 samples");
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (!std::isfinite(time[i]) || !std::isfinite(displacement[i]))
      throw std::invalid_argument("sample " + std::to_string(i + 1) + " is not a finite number");
    if (i > 0 && !(time[i] > time[i - 1]))
      throw std::invalid_argument("sample " + std::to_string(i + 1) + ": time " + format(time[i]) +
                                  " s does not increase (previous " + format(time[i - 1]) + " s)");
  }
  DisplacementSeries s;
  s.time = std::move(time);
  s.displacement = std::move(displacement);
  s.interpolation = interpolation;
  s.start_time = start_time;
  if (interpolation == Interpolation::Cubic) s.second_derivative = natural_spline_moments(s.time, s.displacement);
  return s;
}

// Linear: X = X_i + (t − t_i) δ_i. Cubic (natural spline in moment form, h = t_{i+1} − t_i, a = t_{i+1} − t,
// b = t − t_i): X = [M_i a³ + M_{i+1} b³]/(6h) + (X_i/h − M_i h/6) a + (X_{i+1}/h − M_{i+1} h/6) b.
double series_displacement(const DisplacementSeries& s, double t) {
  const double tau = t - s.start_time;
  if (tau <= s.time.front()) return s.displacement.front();
  if (tau >= s.time.back()) return s.displacement.back();
  const std::size_t i = interval_of(s.time, tau);
  const double h = s.time[i + 1] - s.time[i], b = tau - s.time[i], a = s.time[i + 1] - tau;
  const double x0 = s.displacement[i], x1 = s.displacement[i + 1];
  if (s.interpolation == Interpolation::Linear) return x0 + (x1 - x0) * (b / h);
  const double M0 = s.second_derivative[i], M1 = s.second_derivative[i + 1];
  return (M0 * a * a * a + M1 * b * b * b) / (6.0 * h) + (x0 / h - M0 * h / 6.0) * a + (x1 / h - M1 * h / 6.0) * b;
}

// The derivative of the same pieces: δ_i (linear); [−M_i a² + M_{i+1} b²]/(2h) + δ_i − (M_{i+1} − M_i) h/6 (cubic).
double series_velocity(const DisplacementSeries& s, double t) {
  const double tau = t - s.start_time;
  if (tau < s.time.front() || tau > s.time.back()) return 0.0;
  const std::size_t i = interval_of(s.time, tau);
  const double h = s.time[i + 1] - s.time[i], b = tau - s.time[i], a = s.time[i + 1] - tau;
  const double slope = (s.displacement[i + 1] - s.displacement[i]) / h;
  if (s.interpolation == Interpolation::Linear) return slope;
  const double M0 = s.second_derivative[i], M1 = s.second_derivative[i + 1];
  return (-M0 * a * a + M1 * b * b) / (2.0 * h) + slope - (M1 - M0) * h / 6.0;
}

DisplacementSeries read_displacement_csv(const std::filesystem::path& file, Interpolation interpolation,
                                         double start_time) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot open the displacement file");
  std::vector<double> time, displacement;
  std::vector<int> lines;
  std::string line;
  int number = 0;
  bool header_allowed = true;
  while (std::getline(in, line)) {
    ++number;
    const std::string text = trim(line);
    if (text.empty() || text[0] == '#') continue;
    const std::vector<std::string> cells = split_cells(text);
    const std::string where = file.string() + ":" + std::to_string(number) + ": ";
    double t = 0.0, x = 0.0;
    const bool numeric = cells.size() >= 1 && parse_number(cells[0], t);
    if (!numeric && header_allowed) {  // a header line such as `time,displacement`
      header_allowed = false;
      continue;
    }
    header_allowed = false;
    if (cells.size() != 2)
      throw std::runtime_error(where + "expected 2 columns (time in s, displacement in m), got " +
                               std::to_string(cells.size()));
    if (!numeric) throw std::runtime_error(where + "the time '" + trim(cells[0]) + "' is not a number");
    if (!parse_number(cells[1], x))
      throw std::runtime_error(where + "the displacement '" + trim(cells[1]) + "' is not a number");
    if (!time.empty() && !(t > time.back()))
      throw std::runtime_error(where + "the time " + format(t) + " s does not increase (line " +
                               std::to_string(lines.back()) + " has " + format(time.back()) + " s)");
    time.push_back(t);
    displacement.push_back(x);
    lines.push_back(number);
  }
  if (time.size() < 2)
    throw std::runtime_error(file.string() + ": expected at least 2 rows of time,displacement, found " +
                             std::to_string(time.size()));
  return make_displacement_series(std::move(time), std::move(displacement), interpolation, start_time);
}

}  // namespace inundate::sim::forcing
