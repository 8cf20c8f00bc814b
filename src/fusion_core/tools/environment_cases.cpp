// Prints the thesis chapter 4 behaviour examples (Cases I-IV, forgetting, reaction times) with the
// sensor models of config/environment_models.yaml, for docs/environment_fusion.md.
// Usage: fusion_core_environment_cases [environment_models.yaml]
#include "fusion_core/environment/cell_belief.h"
#include "fusion_core/environment/cell_network.h"
#include "fusion_core/environment/environment_models.h"

#include <cstdio>
#include <exception>

using namespace fusion_core::environment;

namespace {

double posterior(const EnvironmentModels& m, double r, const Likelihood* sonar,
                 const Likelihood* vision) {
  CellNetwork net(0.5, m.evidence_bound);
  if (sonar)
    net.observe(net.addSensor("sonar"), *sonar, m.sensor("sonar_ring").model->reliability(r, 0));
  if (vision)
    net.observe(net.addSensor("vision"), *vision, m.sensor("vision").model->reliability(r, 0));
  return net.belief();
}

int reaction(const EnvironmentModels& m, Likelihood history, Likelihood change) {
  const Reliability r = m.sensor("sonar_ring").model->reliability(1.0, 0.0);
  CellNetwork net(0.5, m.evidence_bound);
  const int s = net.addSensor("sonar");
  for (int t = 0; t < 200; ++t) net.observe(s, history, r);
  for (int n = 1; n <= 1000; ++n) {
    net.observe(s, change, r);
    if (net.belief() < 0.5) return n;
  }
  return -1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const EnvironmentModels m =
        loadEnvironmentModels(argc > 1 ? argv[1] : defaultEnvironmentModelsPath());
    const Likelihood pos{0.7, 0.2}, neg{0.2, 0.7};
    std::printf("R[m]  hit_u  fa_u   hit_v  fa_v  | I:u    I:v    II:uv  II-:uv III:u+v-\n");
    for (double r : {0.3, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 5.0, 7.0, 10.0}) {
      const Reliability u = m.sensor("sonar_ring").model->reliability(r, 0);
      const Reliability v = m.sensor("vision").model->reliability(r, 0);
      std::printf("%4.1f  %.3f  %.3f  %.3f  %.3f | %.3f  %.3f  %.3f  %.3f  %.3f\n", r, u.hit,
                  u.false_alarm, v.hit, v.false_alarm, posterior(m, r, &pos, nullptr),
                  posterior(m, r, nullptr, &pos), posterior(m, r, &pos, &pos),
                  posterior(m, r, &neg, &neg), posterior(m, r, &pos, &neg));
    }
    std::printf("reaction (0.6,0.5)->(0.5,0.6): %d readings; ->(0.2,0.9): %d readings\n",
                reaction(m, {0.6, 0.5}, {0.5, 0.6}), reaction(m, {0.6, 0.5}, {0.2, 0.9}));
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
