// A consumer of the package, the way a user would build against it.
#include <proxemics/proxemics.hpp>

#include <cstdio>
#include <cstring>

int main() {
  std::printf("proxemics %s\n", proxemics::version_string);
  return std::strlen(proxemics::version_string) > 0 ? 0 : 1;
}
