// Table 2 of the paper: learning the social model with 3, 4 and 5 people (docs/reproduction.md).
// Prints the paper's numbers beside ours; --json writes them, --data DIR the figures' data.
#include "common/tables.hpp"

int main(int argc, char** argv) {
  return proxemics::examples::main_for(
      argc, argv, "table2",
      {"examples/scenarios/people3.json", "examples/scenarios/people4.json",
       "examples/scenarios/people5.json"},
      "Table 2: learning the social model with the number of people");
}
