/** @file
 *  @brief The velocity gradient on the pairs of the last passes (sph.integrator = "central"). */
#include "physics/pair_lanes.hpp"
#include "physics/sph_passes.hpp"

namespace fragsph {

/// L_i = sum_j V_j (v_j - v_i) (x) (x_i - x_j) f_ij C_i^T over the pairs of the last pass 1 (V_j = m_j /
/// rho_i in the density form), with the positions and volumes of the last pass 2's records, their velocities
/// first set to those of P (reals and ghosts): one record a neighbour read, not four arrays.
void gradient_on_last_pairs(const Particles& P, const SphParams& sp, PassWorkspace& ws, MatField& L) {
    const std::size_t n = P.n_real;
#pragma omp parallel for schedule(static)
    for (std::size_t j = 0; j < P.size(); ++j) {
        ForceNode& r = ws.records.force_mut(j);
        r.vx = P.v.x[j], r.vy = P.v.y[j], r.vz = P.v.z[j];
    }
    const ForceNode* nodes = ws.records.force();
    const bool corr = !P.corr.c[0].empty();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
        thread_local std::vector<std::uint32_t> js;
        thread_local std::vector<double> col;  // 7 columns of the padded pairs
        const PairSpan span = ws.pairs(i);
        const std::uint32_t m = span.n, m_pad = lanes::padded(m);
        if (js.size() < m) js.resize(m);
        if (col.size() < 7 * std::size_t{m_pad}) col.resize(7 * std::size_t{m_pad});
        span.indices(js.data());
        double *X = col.data(), *Y = X + m_pad, *Z = Y + m_pad, *U = Z + m_pad, *V = U + m_pad,
               *W = V + m_pad, *FV = W + m_pad;
        const ForceNode& me = nodes[i];
        for (std::uint32_t k = 0; k < m; ++k) {
            const ForceNode& nb = nodes[js[k]];
            X[k] = me.x - nb.x, Y[k] = me.y - nb.y, Z[k] = me.z - nb.z;
            U[k] = nb.vx - me.vx, V[k] = nb.vy - me.vy, W[k] = nb.vz - me.vz;
            FV[k] = nb.vol * span.factor(k);
        }
        for (std::uint32_t k = m; k < m_pad; ++k) X[k] = Y[k] = Z[k] = U[k] = V[k] = W[k] = FV[k] = 0.0;
        alignas(64) double acc[9][lanes::kLanes] = {};
        for (std::size_t k0 = 0; k0 < m_pad; k0 += lanes::kLanes) {
            const double *x = X + k0, *y = Y + k0, *z = Z + k0, *u = U + k0, *v = V + k0, *w = W + k0;
            const double* fv = FV + k0;
#pragma omp simd
            for (std::size_t l = 0; l < lanes::kLanes; ++l) {
                const double gx = x[l] * fv[l], gy = y[l] * fv[l], gz = z[l] * fv[l];
                acc[0][l] += u[l] * gx, acc[1][l] += u[l] * gy, acc[2][l] += u[l] * gz;
                acc[3][l] += v[l] * gx, acc[4][l] += v[l] * gy, acc[5][l] += v[l] * gz;
                acc[6][l] += w[l] * gx, acc[7][l] += w[l] * gy, acc[8][l] += w[l] * gz;
            }
        }
        Mat3 A;
        A << lanes::sum(acc[0]), lanes::sum(acc[1]), lanes::sum(acc[2]), lanes::sum(acc[3]),
            lanes::sum(acc[4]), lanes::sum(acc[5]), lanes::sum(acc[6]), lanes::sum(acc[7]),
            lanes::sum(acc[8]);
        // As pass 1 forms L from its sums (gradient_pairs.cpp): the density form's weights are the masses.
        if (sp.density_form)
            L.set(i, A * (1.0 / me.rho));
        else
            L.set(i, corr ? Mat3(A * P.corr.get(i).transpose()) : A);
    }
}

}  // namespace fragsph
