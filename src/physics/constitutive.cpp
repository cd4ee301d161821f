/** @file
 *  @brief Constitutive update, templated on the EOS so the inner loop has no dispatch. */
#include "physics/constitutive.hpp"

#include <cmath>

#include "core/thread_block.hpp"

namespace fragsph {

namespace {

template <class Eos>
void update(Particles& P, const Material& mat, const Eos& eos, bool density_form, PassRecords& records,
            std::size_t i0, std::size_t i1) {
    const double G = mat.shear_modulus();
    for (std::size_t i = i0; i < i1; ++i) {
        const double rho = P.rho[i];
        const bool failed = P.failed[i] != 0;
        const double p_eos = eos.pressure(rho, P.e[i]);
        const double p = failed ? std::max(p_eos, 0.0) : p_eos;
        P.p[i] = p;
        const bool shear = G > 0.0 && !failed;
        P.cs[i] = std::sqrt(eos.bulk_c2_at(rho, p_eos) + (shear ? 4.0 * G / (3.0 * rho) : 0.0));

        const Sym6 S = P.S.get(i);
        const Mat3 sigma = to_mat(S) - p * Mat3::Identity();
        Mat3 T;
        if (density_form)
            T = sigma * (1.0 / (rho * rho));
        else if (P.corr.c[0].empty())
            T = sigma;  // C = I (Particles::keeps_corr)
        else
            T = sigma * P.corr.get(i);
        put_stress(records, i, T);

        const Mat3 L = P.L.get(i);
        const Mat3 D = 0.5 * (L + L.transpose());
        const Mat3 W = 0.5 * (L - L.transpose());
        P.drho[i] = -rho * L.trace();
        if (!P.h.empty()) P.dh[i] = P.h[i] * L.trace() / 3.0;  // h ~ rho^(-1/3) (LS-DYNA's default rule)
        P.de[i] = (sigma.cwiseProduct(D)).sum() / rho;
        if (shear) {
            const Mat3 Sm = to_mat(S);
            const Mat3 Dd = D - (D.trace() / 3.0) * Mat3::Identity();
            // Sm W^T = (W Sm)^T to the bit: Sm is symmetric, and each coefficient of either product sums the
            // same three products in the same order, so one product serves both (45 operations fewer).
            const Mat3 WS = W * Sm;
            P.dS.set(i, to_sym(2.0 * G * Dd + WS + WS.transpose()));
        } else {
            P.dS.set(i, Sym6{0, 0, 0, 0, 0, 0});
        }
    }
}

}  // namespace

void constitutive_pass(Particles& P, const Material& mat, bool density_form, PassRecords& records,
                       BalancedBlocks* blocks) {
    const std::size_t n = P.n_real;
    auto block = [&](std::size_t i0, std::size_t i1) {
        if (mat.eos_kind == EosKind::MieGruneisen)
            update(P, mat, mat.mg, density_form, records, i0, i1);
        else
            update(P, mat, mat.linear, density_form, records, i0, i1);
    };
#pragma omp parallel
    {
        if (blocks) {
            blocks->timed(n, block);
        } else {
            const auto [i0, i1] = thread_block(n);
            block(i0, i1);
        }
    }
    if (blocks) blocks->rebalance();
}

void put_stress(PassRecords& records, std::size_t i, const Mat3& T) {
    double* Ti = records.begin_force(i).T;
    for (int c = 0; c < 9; ++c) Ti[c] = T(c / 3, c % 3);
}

double particle_pressure(const Material& mat, double rho, double e, bool failed) {
    const double p =
        mat.eos_kind == EosKind::MieGruneisen ? mat.mg.pressure(rho, e) : mat.linear.pressure(rho, e);
    return failed ? std::max(p, 0.0) : p;
}

}  // namespace fragsph
