// libFuzzer target: arbitrary rule text -> RuleError or a syntax tree whose indices are valid.
#include <proxemics/fuzzy/rule_parser.hpp>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const auto rule = proxemics::fuzzy::parse_rule(text);
    // Post-order invariant: children before parents, every leaf a valid proposition.
    for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
      const auto& n = rule.nodes[i];
      if (n.kind == proxemics::fuzzy::AntecedentNode::Kind::Proposition) {
        if (n.proposition >= rule.propositions.size()) std::abort();
      } else if (n.left >= i || n.right >= i) {
        std::abort();
      }
    }
    if (rule.nodes.empty() || rule.consequents.empty()) std::abort();
  } catch (const proxemics::fuzzy::RuleError&) {
  }
  return 0;
}
