#include "speech/answer.hpp"

#include <algorithm>

#include "speech/grammar_words.hpp"
#include "speech/speech_text.hpp"

namespace kiosk::speech {

namespace {

struct Said {
  std::string_view text;
  AnswerKind kind;
  std::int32_t pick;
};

// Chosen as people answer a yes/no question and a numbered list; "right" alone is left out
// (a direction word a visitor may use in a new request).
constexpr Said kAnswers[] = {{"yes", AnswerKind::yes, -1},
                             {"yeah", AnswerKind::yes, -1},
                             {"yes please", AnswerKind::yes, -1},
                             {"that's right", AnswerKind::yes, -1},
                             {"that is right", AnswerKind::yes, -1},
                             {"correct", AnswerKind::yes, -1},
                             {"ok", AnswerKind::yes, -1},
                             {"okay", AnswerKind::yes, -1},
                             {"sure", AnswerKind::yes, -1},
                             {"that's it", AnswerKind::yes, -1},
                             {"no", AnswerKind::no, -1},
                             {"nope", AnswerKind::no, -1},
                             {"wrong", AnswerKind::no, -1},
                             {"no thanks", AnswerKind::no, -1},
                             {"not that", AnswerKind::no, -1},
                             {"not that one", AnswerKind::no, -1},
                             {"that's wrong", AnswerKind::no, -1},
                             {"none of them", AnswerKind::no, -1},
                             {"one", AnswerKind::pick, 0},
                             {"two", AnswerKind::pick, 1},
                             {"three", AnswerKind::pick, 2},
                             {"number one", AnswerKind::pick, 0},
                             {"number two", AnswerKind::pick, 1},
                             {"number three", AnswerKind::pick, 2},
                             {"the first", AnswerKind::pick, 0},
                             {"the second", AnswerKind::pick, 1},
                             {"the third", AnswerKind::pick, 2},
                             {"the first one", AnswerKind::pick, 0},
                             {"the second one", AnswerKind::pick, 1},
                             {"the third one", AnswerKind::pick, 2},
                             {"the top one", AnswerKind::pick, 0}};

std::vector<std::string> texts(std::span<const std::string_view> list) { return {list.begin(), list.end()}; }

std::string kind_rule(const AnswerGrammar& g, AnswerKind kind) {
  std::vector<std::string> items;
  for (const AnswerPhrase& p : g.phrases)
    if (p.kind == kind) items.push_back(join_words(p.words));
  return jsgf_alternatives(items);
}

}  // namespace

std::string_view answer_name(AnswerKind k) {
  switch (k) {
    case AnswerKind::none:
      return "none";
    case AnswerKind::yes:
      return "yes";
    case AnswerKind::no:
      return "no";
    case AnswerKind::pick:
      return "pick";
  }
  return "?";
}

Result<AnswerGrammar> build_answer_grammar(const Grammar& requests, const PronunciationLookup& lookup,
                                           const GrammarOptions& options) {
  AnswerGrammar g;
  for (const Said& a : kAnswers) {
    std::vector<std::string> words = split_on_spaces(a.text);
    auto missing = std::find_if(words.begin(), words.end(), [&](const std::string& w) { return !lookup(w); });
    if (missing != words.end()) {
      g.warnings.push_back("answer '" + std::string(a.text) + "' left out: '" + *missing +
                           "' is not in the dictionary");
      continue;
    }
    g.phrases.push_back({std::move(words), a.kind, a.pick});
  }
  for (AnswerKind k : {AnswerKind::yes, AnswerKind::no, AnswerKind::pick})
    if (std::none_of(g.phrases.begin(), g.phrases.end(), [k](const AnswerPhrase& p) { return p.kind == k; }))
      return make_error("answer grammar: the dictionary can say no '" + std::string(answer_name(k)) + "' answer");
  std::stable_sort(g.phrases.begin(), g.phrases.end(),
                   [](const AnswerPhrase& x, const AnswerPhrase& y) { return x.words.size() > y.words.size(); });
  std::vector<std::string> names, fillers;
  for (const DestinationPhrase& p : requests.phrases) names.push_back(join_words(p.words));
  for (std::string_view phone : model_phones())
    fillers.push_back("/" + jsgf_weight(options.garbage_weight) + "/ " + phone_word(phone));
  const std::string opener = options.openers ? "[<opener>] " : "";
  g.jsgf = "#JSGF V1.0;\ngrammar answer;\npublic <utterance> = <reply> | <garbage>;\n";
  g.jsgf += "<reply> = " + opener +
            "(<yes> | <no> | <pick> | (<no> [please] [<prefix>] | <prefix>) [the] <destination>) [<suffix>];\n";
  g.jsgf += "<yes> = " + kind_rule(g, AnswerKind::yes) + ";\n";
  g.jsgf += "<no> = " + kind_rule(g, AnswerKind::no) + ";\n";
  g.jsgf += "<pick> = " + kind_rule(g, AnswerKind::pick) + ";\n";
  if (options.openers) g.jsgf += "<opener> = " + jsgf_alternatives(texts(request_openers())) + ";\n";
  g.jsgf += "<prefix> = " + jsgf_alternatives(texts(carrier_prefixes())) + ";\n";
  g.jsgf += "<suffix> = " + jsgf_alternatives(texts(carrier_suffixes())) + ";\n";
  g.jsgf += "<destination> = " + jsgf_alternatives(names) + ";\n";
  g.jsgf += "<garbage> = <filler>+;\n<filler> = " + jsgf_alternatives(fillers) + ";\n";
  return g;
}

AnswerMatch match_answer(std::span<const AnswerPhrase> phrases, std::span<const std::string> words) {
  for (const AnswerPhrase& p : phrases) {
    if (p.words.empty() || p.words.size() > words.size()) continue;
    auto it = std::search(words.begin(), words.end(), p.words.begin(), p.words.end());
    if (it != words.end()) return {p.kind, p.pick, std::size_t(it - words.begin()), p.words.size()};
  }
  return {};
}

}  // namespace kiosk::speech
