#include "leggen/ga/cma_es.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "leggen/common/assert.h"
#include "state_json.h"

namespace leggen {

using detail::Json;

namespace {

constexpr double kMaxCondition = 1e14;  // cmaes.m limits the condition of C to 1e14
constexpr double kMaxAxisStd = 0.5;     // cmaes.m: maxdx = range / 2 under bounds
constexpr double kTolXFactor = 1e-11;   // cmaes.m: TolX = 1e-11 * max(insigma)
constexpr double kTolFun = 1e-12;       // cmaes.m: TolFun
constexpr double kTolHistFun = 1e-13;   // cmaes.m: TolHistFun

double range(const std::vector<double>& a, const std::vector<double>& b) {
  double lo = a.front(), hi = a.front();
  for (const std::vector<double>* v : {&a, &b}) {
    for (double x : *v) {
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
  }
  return hi - lo;
}

}  // namespace

CmaEsParameters cmaEsDefaultParameters(int n, int lambda) {
  LEG_DEMAND(n >= 1, "CMA-ES needs at least one dimension");
  LEG_DEMAND(lambda == 0 || lambda >= 2, "CMA-ES needs lambda >= 2");
  CmaEsParameters p;
  const double dn = n;
  p.n = n;
  p.lambda = lambda > 0 ? lambda : 4 + static_cast<int>(std::floor(3.0 * std::log(dn)));
  p.mu = p.lambda / 2;

  // Log weights w'_i = ln((lambda + 1) / 2) - ln i, normalised over the mu best.
  double sum = 0.0;
  for (int i = 1; i <= p.mu; ++i) {
    p.weights.push_back(std::log((p.lambda + 1.0) / 2.0) - std::log(static_cast<double>(i)));
    sum += p.weights.back();
  }
  double squares = 0.0;
  for (double& w : p.weights) {
    w /= sum;
    squares += w * w;
  }
  p.muEff = 1.0 / squares;

  // Adaptation constants (tutorial Table 1).
  const double me = p.muEff;
  p.cSigma = (me + 2.0) / (dn + me + 5.0);
  p.dSigma = 1.0 + 2.0 * std::max(0.0, std::sqrt((me - 1.0) / (dn + 1.0)) - 1.0) + p.cSigma;
  p.cC = (4.0 + me / dn) / (dn + 4.0 + 2.0 * me / dn);
  p.c1 = 2.0 / ((dn + 1.3) * (dn + 1.3) + me);
  p.cMu = std::min(1.0 - p.c1, 2.0 * (me - 2.0 + 1.0 / me) / ((dn + 2.0) * (dn + 2.0) + me));
  p.chiN = std::sqrt(dn) * (1.0 - 1.0 / (4.0 * dn) + 1.0 / (21.0 * dn * dn));
  return p;
}

CmaEs::CmaEs(std::vector<GeneBounds> bounds, const OptimizerSettings& settings, std::uint64_t seed)
    : Optimizer(std::move(bounds), seed),
      m_params(cmaEsDefaultParameters(static_cast<int>(geneCount()), settings.cmaes.population)),
      m_sigma0(settings.cmaes.sigma0),
      m_budget(evaluationBudget(settings)),
      m_penalty(geneCount()) {
  LEG_DEMAND(m_sigma0 > 0.0 && m_sigma0 <= kMaxAxisStd, "CMA-ES sigma0 must be within (0, 0.5]");
  const auto n = static_cast<Eigen::Index>(geneCount());
  m_mean = Eigen::VectorXd::Constant(n, 0.5);
  m_meanOld = m_mean;
  m_sigma = m_sigma0;
  m_C = Eigen::MatrixXd::Identity(n, n);
  m_B = Eigen::MatrixXd::Identity(n, n);
  m_D = Eigen::VectorXd::Ones(n);
  m_pSigma = Eigen::VectorXd::Zero(n);
  m_pC = Eigen::VectorXd::Zero(n);
  setPopulation(sampleGeneration());
}

bool CmaEs::done() const {
  if (!generationComplete()) return false;
  const auto used = static_cast<std::int64_t>(evaluationsUsed());
  return used + m_params.lambda > m_budget || converged();
}

bool CmaEs::converged() const {
  const Eigen::VectorXd spread = m_pC.cwiseAbs().cwiseMax(m_C.diagonal().cwiseSqrt());
  return m_flatFitness || (m_sigma * spread.array() < kTolXFactor * m_sigma0).all();
}

Genes CmaEs::meanGenes() const { return toGenes(m_mean.cwiseMax(0.0).cwiseMin(1.0)); }

Genes CmaEs::toGenes(const Eigen::VectorXd& unit) const {
  Genes genes(geneCount());
  for (std::size_t i = 0; i < genes.size(); ++i) {
    const GeneBounds& b = bounds()[i];
    genes[i] = std::clamp(b.lo + unit(static_cast<Eigen::Index>(i)) * (b.hi - b.lo), b.lo, b.hi);
  }
  return genes;
}

std::vector<Individual> CmaEs::sampleGeneration() {
  const auto n = static_cast<Eigen::Index>(geneCount());
  const Eigen::Index lambda = m_params.lambda;
  m_z.resize(n, lambda);
  m_x.resize(n, lambda);
  std::vector<Individual> population(static_cast<std::size_t>(lambda));
  for (Eigen::Index k = 0; k < lambda; ++k) {
    // x_k = m + sigma B D z_k; the genome handed out is its projection onto the box.
    for (Eigen::Index i = 0; i < n; ++i) m_z(i, k) = rng().gaussian();
    m_x.col(k) = m_mean + m_sigma * (m_B * m_D.cwiseProduct(m_z.col(k)));
    population[static_cast<std::size_t>(k)].genes = toGenes(m_x.col(k).cwiseMax(0.0).cwiseMin(1.0));
  }
  return population;
}

std::vector<Individual> CmaEs::breed() { return sampleGeneration(); }

void CmaEs::closeGeneration() {
  // Minimise -F, penalised for the distance of each sample to the box it was projected into.
  std::vector<double> raw;
  raw.reserve(population().size());
  for (const Individual& ind : population()) raw.push_back(-ind.fitness);
  const Eigen::MatrixXd xValid = m_x.cwiseMax(0.0).cwiseMin(1.0);
  const std::vector<double> selection =
      m_penalty.penalise(raw, m_x, xValid, m_mean, m_meanOld, m_C, m_sigma, m_params.muEff, generation() + 1);
  const std::vector<int> order = rankSamples(selection);
  checkFlatFitness(raw, selection);
  updateDistribution(order, selection);
}

void CmaEs::checkFlatFitness(const std::vector<double>& raw, const std::vector<double>& selection) {
  // Record this generation's best raw value in a history of 10 + ceil(30 n / lambda) values.
  const auto length =
      static_cast<std::size_t>(10 + std::ceil(30.0 * m_params.n / static_cast<double>(m_params.lambda)));
  if (m_bestHistory.size() >= length) m_bestHistory.erase(m_bestHistory.begin());
  m_bestHistory.push_back(*std::min_element(raw.begin(), raw.end()));
  const int updates = generation() + 1;
  const bool tolFun = updates > 2 && range(selection, m_bestHistory) <= kTolFun;
  const bool tolHistFun = m_bestHistory.size() >= length && range(m_bestHistory, {}) <= kTolHistFun;
  m_flatFitness = tolFun || tolHistFun;
}

std::vector<int> CmaEs::rankSamples(const std::vector<double>& selection) const {
  std::vector<int> order(selection.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return selection[static_cast<std::size_t>(a)] < selection[static_cast<std::size_t>(b)];
  });
  return order;
}

void CmaEs::updateDistribution(const std::vector<int>& order, const std::vector<double>& selection) {
  const CmaEsParameters& p = m_params;
  const auto n = static_cast<Eigen::Index>(geneCount());

  // Recombination: new mean and the weighted mean of the selected z.
  const Eigen::VectorXd meanOld = m_mean;
  Eigen::VectorXd zMean = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd xMean = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < p.mu; ++i) {
    const double w = p.weights[static_cast<std::size_t>(i)];
    zMean += w * m_z.col(order[static_cast<std::size_t>(i)]);
    xMean += w * m_x.col(order[static_cast<std::size_t>(i)]);
  }
  m_meanOld = meanOld;
  m_mean = xMean;

  // Evolution paths; C^-1/2 <y>_w = B zMean.
  m_pSigma = (1.0 - p.cSigma) * m_pSigma + std::sqrt(p.cSigma * (2.0 - p.cSigma) * p.muEff) * (m_B * zMean);
  const double updates = generation() + 1;  // this is update number g + 1
  const double norm = m_pSigma.norm() / std::sqrt(1.0 - std::pow(1.0 - p.cSigma, 2.0 * updates));
  const bool hSigma = norm / p.chiN < 1.4 + 2.0 / (n + 1.0);
  const double pcGain = hSigma ? std::sqrt(p.cC * (2.0 - p.cC) * p.muEff) : 0.0;
  m_pC = (1.0 - p.cC) * m_pC + pcGain * (m_mean - meanOld) / m_sigma;

  updateCovariance(order, meanOld, hSigma);

  // Step size by path length control, then cmaes.m's safeguards.
  m_sigma *= std::exp((p.cSigma / p.dSigma) * (m_pSigma.norm() / p.chiN - 1.0));
  decompose();
  const auto flatIndex = static_cast<std::size_t>(std::ceil(0.1 + p.lambda / 4.0));
  const auto best = static_cast<std::size_t>(order[0]);
  if (selection[best] == selection[static_cast<std::size_t>(order[flatIndex])]) {
    m_sigma *= std::exp(0.2 + p.cSigma / p.dSigma);  // flat fitness: widen the search
  }
  // No axis wider than half the range (cmaes.m applies this before the flat-fitness rule; after
  // it, the cap always holds).
  const double maxAxisStd = std::sqrt(m_C.diagonal().maxCoeff());
  if (m_sigma * maxAxisStd > kMaxAxisStd) m_sigma = kMaxAxisStd / maxAxisStd;
}

void CmaEs::updateCovariance(const std::vector<int>& order, const Eigen::VectorXd& meanOld, bool hSigma) {
  const CmaEsParameters& p = m_params;
  // Rank-mu term: sum w_i y_i y_i^T with y_i = (x_i:lambda - m_old) / sigma.
  const auto n = static_cast<Eigen::Index>(geneCount());
  Eigen::MatrixXd rankMu = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < p.mu; ++i) {
    const Eigen::VectorXd y = (m_x.col(order[static_cast<std::size_t>(i)]) - meanOld) / m_sigma;
    rankMu += p.weights[static_cast<std::size_t>(i)] * (y * y.transpose());
  }
  const double stall = hSigma ? 0.0 : p.c1 * p.cC * (2.0 - p.cC);
  m_C = (1.0 - p.c1 - p.cMu + stall) * m_C + p.c1 * (m_pC * m_pC.transpose()) + p.cMu * rankMu;
}

void CmaEs::decompose() {
  // Enforce symmetry, then B and D from the eigen decomposition of C.
  const Eigen::MatrixXd upper = m_C.triangularView<Eigen::Upper>();
  m_C = upper + upper.transpose() - Eigen::MatrixXd(upper.diagonal().asDiagonal());
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(m_C);
  LEG_DEMAND(solver.info() == Eigen::Success, "CMA-ES: eigen decomposition of C failed");
  Eigen::VectorXd eigenvalues = solver.eigenvalues();
  const auto n = m_C.rows();
  // Limit the condition of C to kMaxCondition, as cmaes.m does.
  if (eigenvalues.minCoeff() <= 0.0) {
    eigenvalues = eigenvalues.cwiseMax(0.0);
    const double lift = eigenvalues.maxCoeff() / kMaxCondition;
    m_C += lift * Eigen::MatrixXd::Identity(n, n);
    eigenvalues.array() += lift;
  }
  if (eigenvalues.maxCoeff() > kMaxCondition * eigenvalues.minCoeff()) {
    const double lift = eigenvalues.maxCoeff() / kMaxCondition - eigenvalues.minCoeff();
    m_C += lift * Eigen::MatrixXd::Identity(n, n);
    eigenvalues.array() += lift;
  }
  m_B = solver.eigenvectors();
  m_D = eigenvalues.cwiseSqrt();
}

nlohmann::json CmaEs::saveOwnState() const {
  using namespace detail;
  Json own = Json::object();
  own["lambda"] = m_params.lambda;
  own["sigma0"] = m_sigma0;
  own["budget"] = m_budget;
  own["mean"] = writeVector(m_mean);
  own["meanOld"] = writeVector(m_meanOld);
  own["sigma"] = m_sigma;
  own["C"] = writeMatrix(m_C);
  own["B"] = writeMatrix(m_B);
  own["D"] = writeVector(m_D);
  own["pSigma"] = writeVector(m_pSigma);
  own["pC"] = writeVector(m_pC);
  own["z"] = writeMatrix(m_z);
  own["x"] = writeMatrix(m_x);
  own["penaltyWeights"] = writeVector(m_penalty.weights());
  own["deltaHistory"] = numbersJson(m_penalty.deltaHistory());
  own["validDeltaSeen"] = m_penalty.validDeltaSeen();
  own["initialPhase"] = m_penalty.initialPhase();
  own["bestHistory"] = numbersJson(m_bestHistory);
  own["flatFitness"] = m_flatFitness;
  return own;
}

void CmaEs::loadOwnState(const nlohmann::json& own, const std::vector<Individual>& population) {
  using namespace detail;
  const std::string path = "/cmaes";
  const auto field = [&](const char* key) -> const Json& { return stateField(own, key, path); };
  const auto at = [&](const char* key) { return path + "/" + key; };
  // The state must come from a run with the same settings.
  Json expected = Json::object();
  expected["lambda"] = m_params.lambda;
  expected["sigma0"] = m_sigma0;
  expected["budget"] = m_budget;
  for (const char* key : {"lambda", "sigma0", "budget"}) {
    if (field(key) != expected[key])
      stateError(at(key), "differs from this run's setting " + expected[key].dump());
  }
  const auto lambda = static_cast<std::size_t>(m_params.lambda);
  if (population.size() != lambda)
    stateError("/population", "must hold " + std::to_string(lambda) + " individuals");

  // Parse everything, then commit.
  const std::size_t n = geneCount();
  Eigen::VectorXd mean = readVector(field("mean"), at("mean"), n);
  Eigen::VectorXd meanOld = readVector(field("meanOld"), at("meanOld"), n);
  const double sigma = readFinite(field("sigma"), at("sigma"));
  if (sigma <= 0.0) stateError(at("sigma"), "must be > 0");
  Eigen::MatrixXd C = readMatrix(field("C"), at("C"), n, n);
  Eigen::MatrixXd B = readMatrix(field("B"), at("B"), n, n);
  Eigen::VectorXd D = readVector(field("D"), at("D"), n);
  Eigen::VectorXd pSigma = readVector(field("pSigma"), at("pSigma"), n);
  Eigen::VectorXd pC = readVector(field("pC"), at("pC"), n);
  Eigen::MatrixXd z = readMatrix(field("z"), at("z"), n, lambda);
  Eigen::MatrixXd x = readMatrix(field("x"), at("x"), n, lambda);
  Eigen::VectorXd weights = readVector(field("penaltyWeights"), at("penaltyWeights"), n);
  std::vector<double> history = readNumbers(field("deltaHistory"), at("deltaHistory"));
  if (history.empty()) stateError(at("deltaHistory"), "must not be empty");
  const bool validDeltaSeen = readBool(field("validDeltaSeen"), at("validDeltaSeen"));
  const bool initialPhase = readBool(field("initialPhase"), at("initialPhase"));
  std::vector<double> bestHistory = readNumbers(field("bestHistory"), at("bestHistory"));
  const bool flatFitness = readBool(field("flatFitness"), at("flatFitness"));

  m_mean = std::move(mean);
  m_meanOld = std::move(meanOld);
  m_sigma = sigma;
  m_C = std::move(C);
  m_B = std::move(B);
  m_D = std::move(D);
  m_pSigma = std::move(pSigma);
  m_pC = std::move(pC);
  m_z = std::move(z);
  m_x = std::move(x);
  m_penalty.restore(std::move(weights), std::move(history), validDeltaSeen, initialPhase);
  m_bestHistory = std::move(bestHistory);
  m_flatFitness = flatFitness;
}

}  // namespace leggen
