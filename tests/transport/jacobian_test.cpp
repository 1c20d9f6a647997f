// The exact Jacobian of the transport operator (jacobian.cpp) against central difference
// quotients of add_advection() + add_diffusion_and_sources(), with respect to the state and to
// the flow fields it is given (face and cell shear rates), for every scheme, segregation
// velocity and diffusivity and n = 1..4, on a column with a nearly empty node in a cell (its
// trust ramp) and a light node in another.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <tuple>

#include "helpers.hpp"

namespace polyseg::transport {
namespace {

using testing::OperatorSpec;

/// Dense copies of what the operator writes.
struct DenseSink final : JacobianSink {
  std::size_t size, faces, cells;
  std::vector<double> state_part, face_part, cell_part;
  DenseSink(std::size_t size_, std::size_t faces_, std::size_t cells_)
      : size(size_),
        faces(faces_),
        cells(cells_),
        state_part(size * size),
        face_part(size * faces),
        cell_part(size * cells) {}
  void state(std::size_t row, std::size_t column, double value) override {
    state_part[row * size + column] += value;
  }
  void face_shear_rate(std::size_t row, std::size_t face, double value) override {
    face_part[row * faces + face] += value;
  }
  void cell_shear_rate(std::size_t row, std::size_t cell, double value) override {
    cell_part[row * cells + cell] += value;
  }
};

struct Column {
  std::vector<double> y, face_shear, cell_shear, pressure;
};

/// A segregating column: weights with M0 = 1, node a near (1 + a/2) mm; cell 3 has a node
/// on its trust ramp (phi between min_weight = 1e-3, see below, and twice that), cell 5 a
/// light node (phi / M0 between 1e-4 and 2e-4).
Column make_column(const TransportOperator& op, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> weight(0.1, 1.0), jitter(0.8, 1.2);
  const int nz = op.grid().nz();
  const int n = op.nodes();
  Column column;
  column.y.assign(op.layout().state_size(op.grid().cells()), 0.0);
  for (int c = 0; c < nz; ++c) {
    std::vector<double> w(n);
    double total = 0.0;
    for (auto& value : w) total += (value = weight(rng));
    if (n > 1 && c == 3) w[n - 1] = 1.5e-3 * total;
    if (n > 1 && c == 5) w[0] = 1.5e-4 * total;
    for (int a = 0; a < n; ++a) {
      testing::phi_of(column.y, op, c, a) = w[a] / total;
      testing::sigma_of(column.y, op, c, a) = w[a] / total * (1.0 + 0.5 * a) * 1e-3 * jitter(rng);
    }
  }
  for (int f = 0; f <= nz; ++f) column.face_shear.push_back(f < nz ? 80.0 + 40.0 * f / nz : 0.0);
  for (int c = 0; c < nz; ++c) {
    column.cell_shear.push_back(0.5 * (column.face_shear[c] + column.face_shear[c + 1]));
    column.pressure.push_back(100.0 * (nz - c - 0.5));
  }
  return column;
}

void rates(const TransportOperator& op, const Column& column, bool with_faces,
           std::vector<double>& out) {
  out.assign(column.y.size(), 0.0);
  FlowFields flow{{}, {}, column.cell_shear, column.pressure, {}};
  if (with_faces) flow.shear_rate_z_faces = column.face_shear;
  op.add_advection(column.y, flow, out);
  op.add_diffusion_and_sources(column.y, flow, out);
}

using Case = std::tuple<std::string, std::string, std::string, int>;

class TransportJacobian : public ::testing::TestWithParam<Case> {};

TEST_P(TransportJacobian, MatchesDifferenceQuotients) {
  const auto& [scheme, segregation, diffusivity, nodes] = GetParam();
  OperatorSpec spec;
  spec.nz = 10;
  spec.lz = 0.015;
  spec.nodes = nodes;
  spec.scheme = scheme;
  spec.segregation = segregation;
  if (segregation == "marks") spec.segregation_parameters = {{"c", 6e4}};
  if (segregation == "schlick") spec.segregation_parameters = {{"C", 0.26}};
  if (segregation == "percolation") spec.segregation_parameters = {{"A", 0.1}};
  if (segregation == "gajjar_gray") spec.segregation_parameters = {{"B", 0.2}};
  spec.diffusivity = diffusivity;
  if (diffusivity == "constant") spec.diffusivity_parameters = {{"D", 1.2e-5}};
  if (diffusivity == "shear" || diffusivity == "shear_mean_square")
    spec.diffusivity_parameters = {{"b", 0.04}};
  spec.constants.inclination = 0.5236;
  // A trust ramp at weights 1e-3..2e-3, where difference quotients resolve it (at the default
  // 1e-8 they drown in the round-off of the other nodes' rates).
  spec.min_weight = 1e-3;
  auto op = testing::make_operator(spec);
  for (bool with_faces : {true, false}) {
    Column column = make_column(*op, 31 + nodes);
    const std::size_t m = column.y.size();
    const std::size_t nz = static_cast<std::size_t>(spec.nz);
    DenseSink exact(m, nz + 1, nz);
    FlowFields flow{{}, {}, column.cell_shear, column.pressure, {}};
    if (with_faces) flow.shear_rate_z_faces = column.face_shear;
    op->add_advection_jacobian(column.y, flow, exact);
    op->add_diffusion_and_sources_jacobian(column.y, flow, exact);

    // Central quotients along each input, scaled by the input's size (phi ~ 1, sigma ~ 1e-3,
    // shear ~ 1e2), compared on the row's largest scaled entry.
    const auto quotient = [&](double& input, double scale, std::vector<double>& column_out) {
      // Relative to the input where it is small (a nearly empty node's weight is ~1e-8).
      const double h = 1e-6 * std::min(scale, std::max(std::abs(input), 1e-6 * scale));
      const double saved = input;
      std::vector<double> plus, minus;
      input = saved + h;
      rates(*op, column, with_faces, plus);
      input = saved - h;
      rates(*op, column, with_faces, minus);
      input = saved;
      column_out.resize(m);
      for (std::size_t i = 0; i < m; ++i) column_out[i] = (plus[i] - minus[i]) / (2 * h) * scale;
    };
    struct Entry {
      std::size_t row;
      double exact, quotient;
      std::string what;
    };
    std::vector<Entry> entries;
    std::vector<double> row_scale(m, 0.0), dq;
    const auto record = [&](double* exact_column, std::size_t stride, double scale,
                            const std::string& what) {
      for (std::size_t i = 0; i < m; ++i) {
        row_scale[i] = std::max(row_scale[i], std::abs(dq[i]));
        entries.push_back({i, exact_column[i * stride] * scale, dq[i], what});
      }
    };
    for (std::size_t j = 0; j < m; ++j) {
      const double scale = (j % (2 * nodes)) < static_cast<std::size_t>(nodes) ? 1.0 : 1e-3;
      quotient(column.y[j], scale, dq);
      record(exact.state_part.data() + j, m, scale, "y[" + std::to_string(j) + "]");
    }
    if (with_faces) {
      for (std::size_t f = 1; f < nz; ++f) {
        quotient(column.face_shear[f], 100.0, dq);
        record(exact.face_part.data() + f, nz + 1, 100.0, "face shear " + std::to_string(f));
      }
    }
    for (std::size_t c = 0; c < nz; ++c) {
      quotient(column.cell_shear[c], 100.0, dq);
      record(exact.cell_part.data() + c, nz, 100.0, "cell shear " + std::to_string(c));
    }
    for (const Entry& e : entries)
      EXPECT_NEAR(e.exact, e.quotient, 1e-5 * row_scale[e.row] + 1e-300)
          << "row " << e.row << " d/d " << e.what << (with_faces ? " (face shear rates)" : "");
  }
}

INSTANTIATE_TEST_SUITE_P(Closures, TransportJacobian,
                         ::testing::Values(Case{"upwind", "marks", "constant", 2},
                                           Case{"upwind", "marks", "constant", 1},
                                           Case{"upwind", "marks", "constant", 3},
                                           Case{"upwind", "marks", "constant", 4},
                                           Case{"limited", "marks", "constant", 2},
                                           Case{"limited-minmod", "marks", "constant", 3},
                                           Case{"upwind", "schlick", "shear", 2},
                                           Case{"upwind", "percolation", "shear_mean_square", 3},
                                           Case{"limited", "gajjar_gray", "shear", 4},
                                           Case{"upwind", "none", "constant", 2},
                                           Case{"upwind", "marks", "none", 2}));

TEST(TransportJacobian, RefusesGridsAndNodeCountsItDoesNotCover) {
  OperatorSpec spec;
  spec.nx = 3;
  auto wide = testing::make_operator(spec);
  DenseSink sink(1, 1, 1);
  std::vector<double> y(wide->layout().state_size(wide->grid().cells()), 0.1);
  EXPECT_THROW(wide->add_advection_jacobian(y, {}, sink), std::invalid_argument);
  spec.nx = 1;
  spec.nodes = 5;
  auto many = testing::make_operator(spec);
  y.assign(many->layout().state_size(many->grid().cells()), 0.1);
  try {
    many->add_diffusion_and_sources_jacobian(y, {}, sink);
    ADD_FAILURE() << "5 nodes accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("at most 4 nodes"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace polyseg::transport
