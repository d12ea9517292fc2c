#include "jawsim/plugin/scenario/artisynth_probe.h"

#include <optional>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/plugin/output/sto_writer.h"
#include "jawsim/plugin/xml/strict_xml.h"

namespace jawsim::plugin::scenario {

using fem::InputError;

namespace {

struct Token {
  std::string text;
  int line = 0;
};

/// Splits into white-space separated tokens with their line numbers, dropping '#' comments.
std::vector<Token> tokenize(const std::string& text) {
  std::vector<Token> tokens;
  int line = 1;
  std::string current;
  int current_line = 1;
  bool in_comment = false;
  auto flush = [&]() {
    if (!current.empty()) tokens.push_back(Token{current, current_line});
    current.clear();
  };
  for (char c : text) {
    if (c == '\n') {
      flush();
      in_comment = false;
      ++line;
    } else if (in_comment) {
      continue;
    } else if (c == '#') {
      flush();
      in_comment = true;
    } else if (c == ' ' || c == '\t' || c == '\r' || c == ',') {
      flush();
    } else {
      if (current.empty()) current_line = line;
      current += c;
    }
  }
  flush();
  return tokens;
}

}  // namespace

ArtisynthProbe parseArtisynthProbe(const std::string& text, const std::string& display_name) {
  const std::vector<Token> tokens = tokenize(text);
  std::size_t next = 0;
  auto where = [&](std::size_t index) {
    const int line = index < tokens.size() ? tokens[index].line
                                           : (tokens.empty() ? 1 : tokens.back().line);
    return display_name + ":" + std::to_string(line);
  };
  const std::string header_fix =
      "an ArtiSynth probe file starts with 'startTime stopTime timeScale', then "
      "'Linear|CubicStep vectorSize explicit', then 'time value' knots";
  auto number = [&](const char* what) {
    JAWSIM_THROW_UNLESS(next < tokens.size(), where(next),
                        std::string("the file ends where ") + what + " is expected", header_fix);
    const std::optional<double> value = xml::parseFiniteDouble(tokens[next].text);
    JAWSIM_THROW_UNLESS(value.has_value(), where(next),
                        std::string(what) + " is '" + tokens[next].text +
                            "', which is not a finite number",
                        header_fix);
    ++next;
    return *value;
  };

  ArtisynthProbe probe;
  probe.start_time_s = number("startTime");
  probe.stop_time_s = number("stopTime");
  probe.time_scale = number("timeScale");
  JAWSIM_THROW_UNLESS(probe.stop_time_s >= probe.start_time_s, where(0),
                      "stopTime " + output::formatDouble(probe.stop_time_s) +
                          " is before startTime " + output::formatDouble(probe.start_time_s),
                      "make stopTime ≥ startTime");
  JAWSIM_THROW_UNLESS(probe.time_scale > 0, where(2),
                      "timeScale is " + output::formatDouble(probe.time_scale) +
                          "; it must be positive",
                      "write a positive time scale (1 for knots in seconds)");

  JAWSIM_THROW_UNLESS(next < tokens.size(), where(next), "the interpolation line is missing",
                      header_fix);
  const std::size_t interpolation_token = next;
  const std::string interpolation = tokens[next++].text;
  if (interpolation == "Linear") {
    probe.interpolation = Interpolation::kLinear;
  } else if (interpolation == "CubicStep") {
    probe.interpolation = Interpolation::kSmoothStep;
  } else {
    throw InputError(where(interpolation_token),
                     "interpolation '" + interpolation + "' is not supported",
                     "use Linear or CubicStep (ArtiSynth's names, case as written)");
  }
  JAWSIM_THROW_UNLESS(next < tokens.size(), where(next), "the vector size is missing", header_fix);
  const std::optional<int> size = xml::parseInt(tokens[next].text);
  JAWSIM_THROW_UNLESS(size && *size >= 1, where(next),
                      "the vector size '" + tokens[next].text + "' is not a positive integer",
                      header_fix);
  probe.declared_vector_size = *size;
  ++next;
  JAWSIM_THROW_UNLESS(next < tokens.size(), where(next),
                      "'explicit' or a time step is missing after the vector size", header_fix);
  std::optional<double> time_step;
  if (tokens[next].text != "explicit") {
    time_step = xml::parseFiniteDouble(tokens[next].text);
    JAWSIM_THROW_UNLESS(time_step && *time_step > 0, where(next),
                        "'" + tokens[next].text + "' is neither 'explicit' nor a positive time step",
                        header_fix);
  }
  ++next;

  const std::size_t first_knot_token = next;
  while (next < tokens.size()) {
    const std::size_t knot_token = next;
    Knot knot;
    if (time_step) {
      knot.time_s = *time_step * static_cast<double>(probe.knots.size());
    } else {
      knot.time_s = number("a knot time");
      JAWSIM_THROW_UNLESS(next < tokens.size(), where(knot_token),
                          "the last knot has a time but no value",
                          "write each knot as 'time value'");
    }
    knot.value = number("a knot value");
    JAWSIM_THROW_UNLESS(probe.knots.empty() || knot.time_s > probe.knots.back().time_s,
                        where(knot_token),
                        "knot time " + output::formatDouble(knot.time_s) +
                            " does not follow the previous one " +
                            output::formatDouble(probe.knots.back().time_s),
                        "list knots with strictly increasing times");
    JAWSIM_THROW_UNLESS(knot.value >= 0 && knot.value <= 1, where(knot_token),
                        "excitation " + output::formatDouble(knot.value) + " is outside [0, 1]",
                        "write excitations between 0 and 1");
    probe.knots.push_back(knot);
  }
  JAWSIM_THROW_UNLESS(!probe.knots.empty(), where(first_knot_token), "the probe has no knots",
                      "add 'time value' lines after the interpolation line");
  return probe;
}

ExcitationSpec makeExcitationFromProbe(const ArtisynthProbe& probe, const std::string& target,
                                       const std::string& source) {
  ExcitationSpec spec;
  spec.target = target;
  spec.interpolation = probe.interpolation;
  spec.source = source;
  spec.hold_from_s = probe.stop_time_s;
  for (const Knot& knot : probe.knots) {
    spec.knots.push_back(Knot{probe.start_time_s + probe.time_scale * knot.time_s, knot.value});
  }
  return spec;
}

}  // namespace jawsim::plugin::scenario
