//! \file main.cpp
//! `tuft`: export, render, inspect and bake hairstyle projects from the command line.
//! Every failure is one line on stderr, "tuft: <message>", printable characters only, and an
//! exit status: 2 for bad input (a project, an option, an output that cannot be one), 1 for
//! any other failure, 3 when a rendered picture differs from its baseline. Outputs are written
//! atomically, so a failure leaves no partial file.

#include "commands.h"
#include "messages.h"

#include "tuft/error.h"
#include "tuft/vtk/render.h"

#include <CLI/CLI.hpp>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkOutputWindow.h>
#include <vtkSMPTools.h>

#include <cmath>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <set>
#include <string>
#include <vector>

namespace {

constexpr int kExitFailure = 1;
constexpr int kExitBadInput = 2;

// The command line's arguments and the most of each that a message repeats (messages.h): set
// before anything can fail, so that an option given 100 000 characters is not echoed whole.
std::vector<tuft::cli::EchoedArgument> echoed;

int fail(int status, const std::string& message) {
  std::cerr << "tuft: " << tuft::cli::printable(tuft::cli::withShortenedArguments(message, echoed))
            << "\n";
  return status;
}

// What a message may repeat of each argument: kMaxEchoedValue of the value of an option in
// `valueOptions` (given as "--name VALUE" or "--name=VALUE"), kMaxEchoedPath of anything else
// (a path); while the command line is parsed, kMaxEchoedValue of every argument (CLI11 names
// values and stray words, never a path whole).
std::vector<tuft::cli::EchoedArgument>
echoedArguments(int argc, char** argv, const std::set<std::string>& valueOptions, bool parsing) {
  using tuft::cli::kMaxEchoedPath;
  using tuft::cli::kMaxEchoedValue;
  std::vector<tuft::cli::EchoedArgument> out;
  for (int i = 1; i < argc; ++i) {
    const std::string text = argv[i];
    const bool value = i > 1 && valueOptions.count(argv[i - 1]) > 0;
    out.push_back({text, parsing || value ? kMaxEchoedValue : kMaxEchoedPath});
    const std::size_t equals = text.find('=');
    if (text.rfind("--", 0) == 0 && equals != std::string::npos &&
        valueOptions.count(text.substr(0, equals)) > 0)
      out.push_back({text.substr(equals + 1), kMaxEchoedValue});
  }
  return out;
}

// The long names ("--size") of the options of `app` and its commands that take a value which
// is not a file.
std::set<std::string> valueOptionNames(const CLI::App& app,
                                       const std::set<const CLI::Option*>& files) {
  std::set<std::string> names;
  const auto add = [&](const CLI::App& command) {
    for (const CLI::Option* option : command.get_options()) {
      if (option->get_positional() || option->get_type_size_max() == 0 || files.count(option))
        continue;
      for (const std::string& name : option->get_lnames()) names.insert("--" + name);
    }
  };
  add(app);
  for (const CLI::App* command : app.get_subcommands([](const CLI::App*) { return true; }))
    add(*command);
  return names;
}

// VTK prints its errors and warnings itself, several coloured lines each, through its output
// window and vtkLogger. The bridge turns the ones that matter into errors of its own; the
// rest must not reach the user's terminal. TUFT_VTK_LOG=1 shows them, for debugging.
class SilentOutputWindow : public vtkOutputWindow {
public:
  static SilentOutputWindow* New() { return new SilentOutputWindow; }
  void DisplayText(const char*) override {}
};

void quietVtk() {
  const char* log = std::getenv("TUFT_VTK_LOG");
  if (log && *log && std::string(log) != "0") return;
  vtkNew<SilentOutputWindow> window;
  vtkOutputWindow::SetInstance(window);
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
}

// VTK's parallel loops (array ranges in its writers) run on TBB, which throws from deep inside
// VTK when it cannot start a thread; the program's own threads (tuft/parallel.h) fall back
// to fewer instead. VTK's loops here are small: they run on the calling thread.
void vtkOnOneThread() {
  (void)vtkSMPTools::SetBackend("Sequential");
}

// The option values that are numbers of the real line: NaN and infinity are no threshold.
CLI::Validator finiteNonNegative() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::size_t used = 0;
        double value = 0.0;
        try {
          value = std::stod(text, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used != text.size() || text.empty() || !std::isfinite(value) || value < 0.0)
          return text + " is not a finite number of 0 or more";
        return "";
      },
      "T >= 0");
}

// A finite number in [low, high] (above `low` only, when lowOpen), for the simulation's times
// and angles: "1e400", "nan" and "inf" are refused by name.
CLI::Validator finiteBetween(double low, double high, bool lowOpen, const std::string& what) {
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        std::size_t used = 0;
        double value = 0.0;
        try {
          value = std::stod(text, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        const bool above = lowOpen ? value > low : value >= low;
        if (used != text.size() || text.empty() || !std::isfinite(value) || !above || value > high)
          return text + " is not " + what;
        return "";
      },
      "S");
}

} // namespace

int main(int argc, char** argv) {
  CLI::App app{"tuft: export, render, inspect and bake hairstyles made of tufts", "tuft"};
  app.set_version_flag("--version", std::string("tuft ") + TUFT_VERSION);
  app.require_subcommand(1);
  int threads = 0;
  // A range of its own: CLI::NonNegativeNumber's message names DBL_MAX in 309 digits.
  app.add_option("--threads", threads, "worker threads for the sweep, 0..1024 (0 = all)")
      ->check(CLI::Range(0, 1024));

  tuft::cli::ExportOptions exportOptions;
  CLI::App* exportCommand =
      app.add_subcommand("export", "sweep the hairstyle and write it as a mesh file");
  // The options whose values are files: repeated whole in messages (up to kMaxEchoedPath).
  std::set<const CLI::Option*> files;
  files.insert(
      exportCommand->add_option("PROJECT", exportOptions.project, "project file (*.tuft.json)")
          ->required());
  files.insert(exportCommand
                   ->add_option("-o,--output", exportOptions.output,
                                "OUT.vtp, .ply, .obj, .stl, .gltf (with its .bin), .glb or .fbx")
                   ->required());
  exportCommand
      ->add_option("--max-triangles", exportOptions.maxTriangles,
                   "fit the hair into N triangles: chooses the ring sides and the sampling, and "
                   "prints the choice")
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            // Whole numbers only, within what the 32-bit index arrays hold.
            const bool digits = !text.empty() && text.size() <= 10 &&
                                text.find_first_not_of("0123456789") == std::string::npos;
            if (digits) {
              const unsigned long long n = std::stoull(text);
              if (n >= 1 && n <= 700000000ull) return "";
            }
            return text + " is not a number of triangles from 1 to 700000000";
          },
          "N"));
  exportCommand
      ->add_option("--sides", exportOptions.sides,
                   "ring sides of every tuft, 3..64 (instead of the project's or the budget's)")
      ->check(CLI::Range(3, 64));
  exportCommand
      ->add_option("--samples", exportOptions.samples,
                   "uniform sampling: K samples per Bezier segment of each stroke and no adaptive "
                   "refinement, 1..64 (a tuft of n control points gets K n - 1 rings)")
      ->check(CLI::Range(1, 64));
  exportCommand->add_flag("--with-head", exportOptions.withHead,
                          "write the head too (its own node in .gltf/.glb/.fbx, TuftId -1 in "
                          "the others)");
  exportCommand->add_flag("--rig", exportOptions.rig,
                          "also write a joint chain per tuft and skin weights (.gltf, .glb, "
                          ".fbx); on for a project whose settings have a rig");
  exportCommand->add_flag("--spring-bones", exportOptions.springBones,
                          "also write the spring-bone physics as VRMC_springBone 1.0 (.gltf, "
                          ".glb); implies --rig");

  tuft::cli::RenderCommandOptions renderOptions;
  CLI::App* renderCommand =
      app.add_subcommand("render", "render the hairstyle on its head to a PNG picture");
  files.insert(
      renderCommand->add_option("PROJECT", renderOptions.project, "project file (*.tuft.json)")
          ->required());
  files.insert(
      renderCommand->add_option("-o,--output", renderOptions.output, "OUT.png")->required());
  renderCommand->add_option("--size", renderOptions.size, "picture size WIDTHxHEIGHT")
      ->capture_default_str();
  renderCommand->add_option("--view", renderOptions.view, "camera position")
      ->check(CLI::IsMember(tuft::vtk::renderViews()))
      ->capture_default_str();
  renderCommand
      ->add_option("--style", renderOptions.style,
                   "hair drawing style; toon: hair and head cel-shaded in flat colour bands, "
                   "with dark outlines")
      ->check(CLI::IsMember(tuft::vtk::renderStyles()))
      ->capture_default_str();
  renderCommand->add_flag("--no-head", renderOptions.noHead, "leave the head out");
  CLI::Option* baseline =
      renderCommand->add_option("--baseline", renderOptions.baseline,
                                "compare with this PNG; exit 3 when it differs or does not exist");
  files.insert(baseline);
  renderCommand
      ->add_option("--threshold", renderOptions.threshold,
                   "largest accepted comparison error (vtkTesting's legacy metric)")
      ->check(finiteNonNegative())
      ->needs(baseline)
      ->capture_default_str();

  renderCommand
      ->add_option("--swing-time", renderOptions.swingTime,
                   "pose the hair at T seconds of its spring bones swinging, the head rocking "
                   "20 degrees about its vertical axis every 1.2 s (as tuft swing does; "
                   "docs/rig.md)")
      ->check(finiteBetween(0.0, 600.0, false, "a time from 0 to 600 seconds"));

  tuft::cli::InfoOptions infoOptions;
  CLI::App* infoCommand =
      app.add_subcommand("info", "print the tuft, fill, point and triangle counts");
  files.insert(infoCommand->add_option("PROJECT", infoOptions.project, "project file (*.tuft.json)")
                   ->required());
  infoCommand->add_flag("--json", infoOptions.json, "print one JSON object");

  tuft::cli::BakeOptions bakeOptions;
  CLI::App* bakeCommand =
      app.add_subcommand("bake", "replace every fill by the tufts it makes, as plain tufts");
  files.insert(bakeCommand->add_option("PROJECT", bakeOptions.project, "project file (*.tuft.json)")
                   ->required());
  files.insert(
      bakeCommand->add_option("-o,--output", bakeOptions.output, "OUT.tuft.json")->required());

  tuft::cli::SwingOptions swingOptions;
  CLI::App* swingCommand = app.add_subcommand(
      "swing", "swing the hair's spring bones with the head rocking, from rest, and print how "
               "the tips move");
  files.insert(
      swingCommand->add_option("PROJECT", swingOptions.project, "project file (*.tuft.json)")
          ->required());
  swingCommand->add_option("--frames", swingOptions.frames, "time steps after the rest pose")
      ->check(CLI::Range(0, 36000))
      ->capture_default_str();
  swingCommand->add_option("--dt", swingOptions.dt, "seconds per step")
      ->check(finiteBetween(0.0, 1.0, true, "a time step of more than 0 and at most 1 second"))
      ->default_str("0.0166667 (1/60)");
  swingCommand
      ->add_option("--amplitude", swingOptions.amplitude,
                   "the head turns this many degrees each way about its vertical axis")
      ->check(finiteBetween(0.0, 90.0, false, "an angle from 0 to 90 degrees"))
      ->capture_default_str();
  swingCommand->add_option("--period", swingOptions.period, "seconds of one rock, there and back")
      ->check(finiteBetween(0.0, 3600.0, true, "a period of more than 0 and at most 3600 seconds"))
      ->capture_default_str();
  swingCommand->add_flag("--json", swingOptions.json,
                         "print every joint's position at every frame as one JSON object "
                         "(glTF frame, metres)");

  const std::set<std::string> valueOptions = valueOptionNames(app, files);
  echoed = echoedArguments(argc, argv, valueOptions, true);

  // CLI11 would report a misspelt command as a missing one; name it instead.
  if (argc > 1 && argv[1][0] != '-') {
    const std::string word = argv[1];
    const auto known =
        app.get_subcommands([&](const CLI::App* sub) { return sub->get_name() == word; });
    if (known.empty()) {
      return fail(kExitBadInput,
                  "unknown command \"" + word +
                      "\"; use export, render, info, bake or swing (see tuft --help)");
    }
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return fail(kExitBadInput, std::string(e.what()) + " (see tuft --help)");
  }

  echoed = echoedArguments(argc, argv, valueOptions, false);
  quietVtk();
  vtkOnOneThread();
  // What the command works on, named by a failure that is not the library's own.
  std::string file;
  std::string verb;
  try {
    exportOptions.threads = renderOptions.threads = infoOptions.threads = threads;
    if (*exportCommand) {
      file = exportOptions.project, verb = "export";
      return tuft::cli::runExport(exportOptions);
    }
    if (*renderCommand) {
      file = renderOptions.project, verb = "render";
      return tuft::cli::runRender(renderOptions);
    }
    if (*infoCommand) {
      file = infoOptions.project, verb = "inspect";
      return tuft::cli::runInfo(infoOptions);
    }
    if (*bakeCommand) {
      file = bakeOptions.project, verb = "bake";
      return tuft::cli::runBake(bakeOptions);
    }
    if (*swingCommand) {
      file = swingOptions.project, verb = "swing";
      return tuft::cli::runSwing(swingOptions);
    }
    return fail(kExitBadInput, "no command given (see tuft --help)");
  } catch (const tuft::RefusedOutput& e) {
    return fail(kExitBadInput, e.what());
  } catch (const tuft::InvalidInput& e) {
    return fail(kExitBadInput, e.what());
  } catch (const tuft::Error& e) {
    return fail(kExitFailure, e.what());
  } catch (const std::exception& e) {
    return fail(kExitFailure, tuft::cli::describeUnexpected(e, file, verb));
  }
}
