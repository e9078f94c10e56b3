// The CMA-ES core shared by the CMA-ES parts of mhbench's optimizers
// (Hansen's purecmaes.m structure): recombination weights, the learning
// rates, the eigen-decomposition of C with its failure guards, and the update
// of the evolution paths, C and sigma from one generation's selected steps.
//
// Users: EA4eig's CMA-ES component (../shared/specs/algorithms/EA4eig.md
// section 5.4) and LSHADE_SPACMA's (LSHADE_SPACMA.md section 5 step 14), which
// differ only in how mu_real follows the population (set by the caller) and
// in what they do when sigma or C degenerates. The operations are written in
// one fixed order, so a caller gets the same bits whichever optimizer it is.
#pragma once

#include <vector>

#include <Eigen/Dense>

namespace mh::cmaes {

// mu = floor(mu_real), w'_k = ln(mu_real + 1/2) - ln k (k = 1..mu),
// w = w' / sum w', mu_eff = (sum w)^2 / sum w^2 = 1 / sum w^2.
struct Weights {
    int mu = 0;
    std::vector<double> w;  // w[k-1] = w_k
    double mueff = 0;
    void set(double mu_real);
};

// c_c, c_sigma, c_1, c_mu, d_sigma from mu_eff, and chi_N (purecmaes.m).
struct Rates {
    double cc = 0, cs = 0, c1 = 0, cmu = 0, damps = 0, chin = 0;
    static Rates from(int dim, double mueff);
    // Decompose when nfes - eigeneval > n / (c1 + cmu) / dim / 10.
    bool decomposition_due(long long nfes, long long eigeneval, int n, int dim) const {
        return static_cast<double>(nfes - eigeneval) > n / (c1 + cmu) / dim / 10;
    }
};

// C = B diag(lambda) B^T, d = sqrt(lambda), the sampling matrix B diag(d) and
// C^{-1/2} = B diag(1/d) B^T. Storage sized once; starts at C = I.
struct Decomposition {
    Eigen::MatrixXd basis, bd, invsqrt, work;
    Eigen::VectorXd d;
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig;

    explicit Decomposition(int dim)
        : basis(Eigen::MatrixXd::Identity(dim, dim)), bd(basis), invsqrt(basis), work(dim, dim),
          d(Eigen::VectorXd::Ones(dim)), eig(dim) {}

    // Back to C = I (B = I, d = 1).
    void reset();
    // Symmetrises C (upper triangle copied onto the lower one) and decomposes
    // it. Returns false, leaving B, d and C^{-1/2} as they were, if C has a
    // non-finite entry or an eigenvalue <= 0 (the caller decides what that
    // means: SPACMA stops the hybridisation, EA4eig's stop test fires).
    bool update(Eigen::MatrixXd& cov);
    // max d / min d (the axis ratio of purecmaes.m's stop test).
    double axis_ratio() const { return d.maxCoeff() / d.minCoeff(); }
};

// The evolution paths, covariance and step size.
struct Paths {
    Eigen::VectorXd ps, pc, step, tmp;
    Eigen::MatrixXd cov;
    double sigma = 0;
    Paths(int dim, double sigma0)
        : ps(Eigen::VectorXd::Zero(dim)), pc(Eigen::VectorXd::Zero(dim)), step(dim), tmp(dim),
          cov(Eigen::MatrixXd::Identity(dim, dim)), sigma(sigma0) {}
    void reset(double sigma0) {
        ps.setZero();
        pc.setZero();
        cov.setIdentity();
        sigma = sigma0;
    }

    // One generation: mean_old -> mean, ysel = the mu selected steps
    // (x_k - mean_old) / sigma as columns, best first, ywsel = w_k ysel_k;
    // nfes = evaluations so far (all of them), n = the current population.
    //   p_s <- (1 - c_s) p_s + sqrt(c_s (2 - c_s) mu_eff) C^{-1/2} (mean - mean_old) / sigma
    //   h_s = [|p_s|^2 / (1 - (1 - c_s)^(2 nfes / n)) / D < 2 + 4 / (D + 1)]
    //   p_c <- (1 - c_c) p_c + h_s sqrt(c_c (2 - c_c) mu_eff) (mean - mean_old) / sigma
    //   C <- (1 - c_1 - c_mu) C + c_1 (p_c p_c^T + (1 - h_s) c_c (2 - c_c) C) + c_mu sum w_k y_k y_k^T
    //   sigma <- sigma exp((c_s / d_s) (|p_s| / chi_N - 1))
    // Returns h_s.
    double update(const Rates& r, double mueff, const Eigen::VectorXd& mean_old, const Eigen::VectorXd& mean,
                  const Eigen::Ref<const Eigen::MatrixXd>& ysel, const Eigen::Ref<const Eigen::MatrixXd>& ywsel,
                  const Eigen::MatrixXd& invsqrt, long long nfes, int n);
};

}  // namespace mh::cmaes
