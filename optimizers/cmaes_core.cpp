#include "optimizers/cmaes_core.hpp"

#include <algorithm>
#include <cmath>

namespace mh::cmaes {

void Weights::set(double mu_real) {
    mu = static_cast<int>(std::floor(mu_real));
    w.resize(static_cast<std::size_t>(mu));
    double sum = 0;
    for (int i = 1; i <= mu; ++i) {
        const double v = std::log(mu_real + 0.5) - std::log(static_cast<double>(i));
        w[static_cast<std::size_t>(i - 1)] = v;
        sum += v;
    }
    double sum2 = 0;
    for (double& v : w) {
        v /= sum;
        sum2 += v * v;
    }
    mueff = 1.0 / sum2;  // (sum w)^2 = 1
}

Rates Rates::from(int dim, double mueff) {
    Rates r;
    const double d = dim, me = mueff;
    r.cc = (4 + me / d) / (d + 4 + 2 * me / d);
    r.cs = (me + 2) / (d + me + 5);
    r.c1 = 2 / ((d + 1.3) * (d + 1.3) + me);
    r.cmu = std::min(1 - r.c1, 2 * (me - 2 + 1 / me) / ((d + 2) * (d + 2) + me));
    r.damps = 1 + 2 * std::max(0.0, std::sqrt((me - 1) / (d + 1)) - 1) + r.cs;
    r.chin = std::sqrt(d) * (1 - 1 / (4 * d) + 1 / (21 * d * d));
    return r;
}

void Decomposition::reset() {
    basis.setIdentity();
    bd.setIdentity();
    invsqrt.setIdentity();
    d.setOnes();
}

bool Decomposition::update(Eigen::MatrixXd& cov) {
    cov.triangularView<Eigen::StrictlyLower>() = cov.transpose();
    if (!cov.allFinite()) return false;
    eig.compute(cov);
    if (eig.info() != Eigen::Success || !eig.eigenvalues().allFinite() || !(eig.eigenvalues()(0) > 0)) return false;
    basis = eig.eigenvectors();
    d = eig.eigenvalues().cwiseSqrt();
    bd.noalias() = basis * d.asDiagonal();
    work.noalias() = basis * d.cwiseInverse().asDiagonal();
    invsqrt.noalias() = work * basis.transpose();
    return true;
}

double Paths::update(const Rates& r, double mueff, const Eigen::VectorXd& mean_old, const Eigen::VectorXd& mean,
                     const Eigen::Ref<const Eigen::MatrixXd>& ysel, const Eigen::Ref<const Eigen::MatrixXd>& ywsel,
                     const Eigen::MatrixXd& invsqrt, long long nfes, int n) {
    const auto dim = static_cast<int>(mean.size());
    step = (mean - mean_old) / sigma;
    tmp.noalias() = invsqrt * step;
    ps = (1 - r.cs) * ps + std::sqrt(r.cs * (2 - r.cs) * mueff) * tmp;
    const double hs_ratio = ps.squaredNorm() / (1 - std::pow(1 - r.cs, 2.0 * static_cast<double>(nfes) / n)) / dim;
    const double hsig = hs_ratio < 2 + 4.0 / (dim + 1) ? 1.0 : 0.0;
    pc = (1 - r.cc) * pc + hsig * std::sqrt(r.cc * (2 - r.cc) * mueff) * step;
    cov *= 1 - r.c1 - r.cmu + r.c1 * (1 - hsig) * r.cc * (2 - r.cc);
    cov.noalias() += r.c1 * pc * pc.transpose();
    cov.noalias() += r.cmu * ywsel * ysel.transpose();
    sigma *= std::exp((r.cs / r.damps) * (ps.norm() / r.chin - 1));
    return hsig;
}

}  // namespace mh::cmaes
