// The Lesson window: the lesson's card (or the experiment's name), the one big Play and the
// "now" line that says what the on-line loop is doing this moment.
#include <algorithm>
#include <cstdio>
#include <string>

#include "core/gp/registry.h"
#include "core/viewer/detail/panels.h"
#include "imgui.h"

namespace kgp::viewer {
namespace {

const ImVec4 kPlayColour(0.18f, 0.52f, 0.28f, 1), kPlayHover(0.22f, 0.62f, 0.33f, 1);

void DrawLessonMenu(App& app, App::Impl& m) {
  if (m.lessons.empty()) return;
  const std::string current = m.lesson >= 0 ? std::to_string(m.lesson + 1) + ". " + m.lessons[m.lesson].card.title
                                            : std::string("(none: ") + app.Main().Document().name + ")";
  ImGui::SetNextItemWidth(-1);  // the whole width: lesson titles are long
  if (ImGui::BeginCombo("##lesson", current.c_str())) {
    for (std::size_t i = 0; i < m.lessons.size(); ++i) {
      const std::string label = std::to_string(i + 1) + ". " + m.lessons[i].card.title;
      if (ImGui::Selectable(label.c_str(), static_cast<int>(i) == m.lesson)) app.OpenLesson(m.lessons[i].id);
    }
    ImGui::EndCombo();
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("The lessons: each an experiment with a card of what to watch, what to try and what it shows.");
}

void DrawHeading(App& app, App::Impl& m) {
  const exp::ExperimentDef& def = app.Main().Document();
  const gp::MethodInfo* method = gp::FindMethod(def.method);
  const std::string methodTitle = method ? method->plainName : def.method;
  ImGui::PushTextWrapPos(0);
  if (m.lesson >= 0) {
    const LessonCard& card = m.lessons[m.lesson].card;
    ImGui::SetWindowFontScale(1.25f);
    ImGui::TextUnformatted(card.title.c_str());
    ImGui::SetWindowFontScale(1);
    ImGui::TextUnformatted(card.intro.c_str());
  } else {
    ImGui::TextUnformatted(def.name.c_str());
  }
  Caption(app.Comparing() ? std::string("Comparing every method on this task, same seed") : "Method in force: " + methodTitle);
  ImGui::PopTextWrapPos();
}

void DrawBigPlay(App& app) {
  const bool atLimit = !app.Running() && app.AtGenerationLimit();
  std::string label = app.Running() ? "Pause" : atLimit ? "Continue (as many generations again)" : "Play";
  label += "##big";
  ImGui::PushStyleColor(ImGuiCol_Button, kPlayColour);
  ImGui::PushStyleColor(ImGuiCol_ButtonHovered, kPlayHover);
  if (ImGui::Button(label.c_str(), ImVec2(-1, ImGui::GetFontSize() * 2.4f))) {
    if (app.Running()) app.Pause();
    else if (atLimit) app.Continue();
    else app.Play();
  }
  ImGui::PopStyleColor(2);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(atLimit ? "The run reached its generations: go on for as many again." : "Evolve on-line while the robot drives (shortcut: space).");
}

}  // namespace

std::string NowLine(const exp::Run& run) {
  const exp::EvolutionMoment now = run.Moment();
  char text[256];
  const int generation = run.Generation();
  if (run.Finished()) {
    std::snprintf(text, sizeof text, "Finished: %d generations of %d tournaments.", generation, now.tournaments);
    return text;
  }
  if (now.individual < 0) {
    std::snprintf(text, sizeof text, "Generation %d: tournament %d of %d is about to begin.", generation + 1,
                  std::min(now.tournament + 1, now.tournaments), now.tournaments);
    return text;
  }
  std::snprintf(text, sizeof text,
                "Generation %d: tournament %d of %d. Contestant %d of %d (individual #%d) drives, "
                "step %d of %d; its fitness so far %.4g.",
                generation + 1, now.tournament + 1, now.tournaments, now.contestant + 1, now.contestants,
                now.individual, now.step, now.steps, now.fitnessSoFar);
  return text;
}

namespace {

// The card's three sections as tabs: one at a time keeps Play and the controls in view.
void DrawCardTabs(const LessonCard& card) {
  if (!ImGui::BeginTabBar("##card")) return;
  const std::pair<const char*, const std::string*> sections[] = {
      {"Watch", &card.watch}, {"Try", &card.tryThis}, {"What it shows", &card.shows}};
  for (const auto& [name, text] : sections) {
    if (!ImGui::BeginTabItem(name)) continue;
    // The rest of the window, scrolling on its own if the text is longer.
    const float minimum = ImGui::GetTextLineHeightWithSpacing() * 4;
    ImGui::BeginChild("##section", ImVec2(-1, std::max(minimum, ImGui::GetContentRegionAvail().y)));
    WrappedText(*text);
    ImGui::EndChild();
    ImGui::EndTabItem();
  }
  ImGui::EndTabBar();
}

}  // namespace

void DrawLesson(App& app, App::Impl& m) {
  if (!BeginPanel(m, m.lesson >= 0 ? "Lesson###Lesson" : "Run###Lesson")) return ImGui::End();
  DrawLessonMenu(app, m);
  DrawHeading(app, m);
  DrawBigPlay(app);
  const exp::Run& run = m.compare && !m.compareRuns.empty() ? m.compareRuns.front()->session.Run() : app.Main().Run();
  WrappedText(NowLine(run));
  const std::string behaviour = m.compare ? std::string() : BehaviourLine(app.Main().Run());
  if (!behaviour.empty()) WrappedText(behaviour);
  DrawControls(app, m);
  if (m.lesson >= 0) DrawCardTabs(m.lessons[static_cast<std::size_t>(m.lesson)].card);
  ImGui::End();
}

}  // namespace kgp::viewer
