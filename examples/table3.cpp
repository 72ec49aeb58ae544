// Table 3 of the paper: 4 people facing into vs out of the group's centre (docs/reproduction.md).
// Prints the paper's numbers beside ours; --json writes them, --data DIR the figures' data.
#include "common/tables.hpp"

int main(int argc, char** argv) {
  return proxemics::examples::main_for(
      argc, argv, "table3",
      {"examples/scenarios/people4_facing_in.json", "examples/scenarios/people4_facing_out.json"},
      "Table 3: learning the social model with 4 people facing different directions");
}
