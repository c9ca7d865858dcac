// Command-line errors that say what is allowed, and which word was not understood.
#include <cmath>
#include <cstdlib>
#include <string>

#include "verbs.h"

namespace ksobi::app {
namespace {

CLI::Validator NumberAtLeast(double low, bool strict, const std::string& allowed) {
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        // finite, as CLI11's ranges up to the largest double asked
        const bool number = !text.empty() && end == text.c_str() + text.size() && std::isfinite(v);
        if (number && (strict ? v > low : v >= low)) return "";
        return "must be " + allowed + ", got '" + text + "'";
      },
      strict ? "POSITIVE" : "NONNEGATIVE");
}

std::string Verbs(const CLI::App& app) {
  std::string out;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    if (!out.empty()) out += ", ";
    out += sub->get_name();
  }
  return out;
}

}  // namespace

const CLI::Validator kPositive = NumberAtLeast(0, true, "a positive number");
const CLI::Validator kNonNegative = NumberAtLeast(0, false, "a number, 0 or more");

std::string CommandLineError(const CLI::App& app, const CLI::Error& e, int argc, char** argv) {
  const std::string what = e.what();
  if (what.find("subcommand is required") == std::string::npos)
    return CLI::FailureMessage::simple(&app, e);
  // walk the words down the verbs: the first that is no verb of its level is the culprit
  const CLI::App* level = &app;
  std::string path = "ksobi";
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word == "--") break;
    if (!word.empty() && word[0] == '-') {
      return path + ": unknown option '" + word + "' before a verb; the verbs: " + Verbs(*level) +
             "\nRun with --help for more information.\n";
    }
    const CLI::App* next = nullptr;
    for (const CLI::App* sub : level->get_subcommands([](const CLI::App*) { return true; })) {
      if (sub->check_name(word)) next = sub;
    }
    if (!next) {
      return path + ": unknown verb '" + word + "'; the verbs: " + Verbs(*level) +
             "\nRun with --help for more information.\n";
    }
    level = next;
    path += " " + word;
  }
  return path + " needs a verb: " + Verbs(*level) + "\nRun with --help for more information.\n";
}

}  // namespace ksobi::app
