#include "core/viewer/lesson.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <string>

namespace kgp::viewer {
namespace {

constexpr std::array<std::string_view, 5> kSpeeds = {"x1", "x10", "x100", "x1000", "turbo"};

std::string_view Trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

// Appends a line of a paragraph: lines of one paragraph join with a space, a blank line
// starts a new paragraph, a "- " bullet starts a line of its own.
void AppendLine(std::string_view line, bool* blankBefore, std::string* text) {
  if (line.empty()) {
    *blankBefore = !text->empty();
    return;
  }
  if (!text->empty()) *text += *blankBefore ? "\n\n" : line.substr(0, 2) == "- " ? "\n" : " ";
  *text += line;
  *blankBefore = false;
}

// "key: value" with a lower-case key: an option line (right after the title).
bool IsOption(std::string_view text) {
  const std::size_t colon = text.find(':');
  if (colon == 0 || colon == std::string_view::npos) return false;
  for (std::size_t i = 0; i < colon; ++i)
    if (text[i] < 'a' || text[i] > 'z') return false;
  return true;
}

struct CardParser {
  LessonCard card;
  base::Diagnostics errors;
  std::string* target = nullptr;  // the text the next lines go to
  bool blankBefore = false;
  bool inOptions = false;  // right after the title
  bool seen[3] = {};       // watch, try, shows

  void Error(int line, const std::string& message) { errors.push_back(base::TextError(line, 1, message)); }

  void Heading(std::string_view name, int line) {
    static const std::array<std::string_view, 3> kSections = {"Watch", "Try", "What it shows"};
    std::string* targets[3] = {&card.watch, &card.tryThis, &card.shows};
    for (std::size_t i = 0; i < kSections.size(); ++i) {
      if (name != kSections[i]) continue;
      if (seen[i]) Error(line, "section '" + std::string(name) + "' appears twice");
      seen[i] = true;
      target = targets[i], blankBefore = false;
      return;
    }
    Error(line, "unknown section '" + std::string(name) + "' (the sections are Watch, Try and What it shows)");
    target = nullptr;
  }

  void Option(std::string_view key, std::string_view value, int line) {
    if (key == "speed") {
      for (std::string_view s : kSpeeds)
        if (value == s) return void(card.speed = std::string(value));
      Error(line, "speed '" + std::string(value) + "' is not one of x1, x10, x100, x1000, turbo");
    } else if (key == "mode") {
      if (value == "run" || value == "compare") return void(card.compare = value == "compare");
      Error(line, "mode '" + std::string(value) + "' is not run or compare");
    } else if (key == "show") {
      if (value == "world" || value == "fitness") return void(card.showFitness = value == "fitness");
      Error(line, "show '" + std::string(value) + "' is not world or fitness");
    } else {
      Error(line, "unknown option '" + std::string(key) + "' (the options are speed, mode and show)");
    }
  }

  void Line(std::string_view raw, int line) {
    const std::string_view text = Trim(raw);
    if (card.title.empty()) {
      if (text.empty()) return;
      if (text.substr(0, 2) != "# " || Trim(text.substr(2)).empty())
        return Error(line, "a card begins with its title: '# Title'");
      card.title = std::string(Trim(text.substr(2)));
      inOptions = true, target = &card.intro;
      return;
    }
    if (text.substr(0, 3) == "## ") return inOptions = false, Heading(Trim(text.substr(3)), line);
    if (inOptions && IsOption(text)) {
      const std::size_t colon = text.find(':');
      return Option(text.substr(0, colon), Trim(text.substr(colon + 1)), line);
    }
    if (!text.empty()) inOptions = false;
    if (text.substr(0, 1) == "#") return Error(line, "a section heading is '## Name'");
    if (target) AppendLine(text, &blankBefore, target);
  }
};

}  // namespace

bool ParseLessonCard(std::string_view text, LessonCard* card, base::Diagnostics* errors) {
  if (text.size() > kMaxLessonCardBytes) {
    errors->push_back(base::TextError(1, 1, "the card is longer than " + std::to_string(kMaxLessonCardBytes / 1024) + " KB"));
    return false;
  }
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // a byte order mark
  CardParser p;
  int line = 1;
  for (std::size_t start = 0; start <= text.size(); ++line) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    p.Line(text.substr(start, end - start), line);
    start = end + 1;
  }
  if (p.card.title.empty()) p.Error(1, "the card is empty: it needs a '# Title'");
  else if (p.card.intro.empty()) p.Error(1, "the card needs an introduction under its title");
  const char* names[3] = {"Watch", "Try", "What it shows"};
  const std::string* texts[3] = {&p.card.watch, &p.card.tryThis, &p.card.shows};
  for (int i = 0; i < 3 && !p.card.title.empty(); ++i)
    if (!p.seen[i] || texts[i]->empty()) p.Error(line - 1, std::string("the card needs a '## ") + names[i] + "' section with text");
  if (!p.errors.empty()) {
    errors->insert(errors->end(), p.errors.begin(), p.errors.end());
    return false;
  }
  *card = std::move(p.card);
  return true;
}

std::string LessonId(std::string_view file) {
  const std::size_t slash = file.find_last_of('/');
  if (slash != std::string_view::npos) file.remove_prefix(slash + 1);
  const std::size_t dot = file.find_last_of('.');
  if (dot != std::string_view::npos && dot > 0) file = file.substr(0, dot);
  std::size_t digits = 0;
  while (digits < file.size() && std::isdigit(static_cast<unsigned char>(file[digits]))) ++digits;
  if (digits > 0 && digits < file.size() && file[digits] == '-') file.remove_prefix(digits + 1);
  return std::string(file);
}

}  // namespace kgp::viewer
