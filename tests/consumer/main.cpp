// A consumer of the package, the way a user would build against it.
#include <proxemics/proxemics.hpp>
#include <proxemics/social/relationship_model.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>

int main() {
  std::printf("proxemics %s\n", proxemics::version_string);
  // The paper's fuzzy social-relationship model: a woman, 2 m away, acquaintance.
  const proxemics::social::RelationshipModeld model;
  const double sigma = model.sigma_si(proxemics::social::Gender::female, 200.0, 0.5);
  std::printf("sigma_si(Fe, 200 cm, 0.5) = %.4f m\n", sigma);
  return std::strlen(proxemics::version_string) > 0 && std::isfinite(sigma) && sigma > 0 ? 0 : 1;
}
