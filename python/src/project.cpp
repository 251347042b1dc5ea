// tuft.Project, tuft.Tuft, tuft.Fill and the generated hairstyle (docs/python.md). Tuft and
// Fill are handles (the project and an id): reading one shows the current project, setting
// an attribute is an edit of the core's edit API (tuft/edits.h), validated with the project
// file's rules before it replaces the project.

#include "attributes.h"
#include "binding.h"

#include "tuft/edits.h"
#include "tuft/error.h"
#include "tuft/sweep.h"

#include <nanobind/ndarray.h>
#include <nanobind/stl/array.h>
#include <nanobind/stl/filesystem.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/shared_ptr.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <filesystem>

namespace tuft::python {

using namespace nb::literals;

namespace {

using State = std::shared_ptr<ProjectState>;

// The errors of the generator and the sweep name a fill or a tuft; the file goes in front,
// as the project reader does for its own (and as the command-line tool says them).
template <class Work> void namingTheProject(const std::string& source, Work work) {
  try {
    work();
  } catch (const LimitExceeded& e) {
    throw LimitExceeded(source + ": " + e.what());
  } catch (const InvalidInput& e) {
    throw InvalidInput(source + ": " + e.what());
  }
}

std::size_t tuftIndex(const Project& project, std::int32_t id) {
  for (std::size_t i = 0; i < project.tufts.size(); ++i)
    if (project.tufts[i].id == id) return i;
  throw nb::key_error(("no tuft with id " + std::to_string(id) + " in the project").c_str());
}

std::size_t fillIndex(const Project& project, std::int32_t id) {
  for (std::size_t i = 0; i < project.fills.size(); ++i)
    if (project.fills[i].id == id) return i;
  throw nb::key_error(("no fill with id " + std::to_string(id) + " in the project").c_str());
}

struct TuftHandle {
  State state;
  std::int32_t id;
  const Tuft& tuft() const { return state->project.tufts[tuftIndex(state->project, id)]; }
};

struct FillHandle {
  State state;
  std::int32_t id;
  const Fill& fill() const { return state->project.fills[fillIndex(state->project, id)]; }
};

//! One tuft of a generated hairstyle: a copy, read-only.
struct GeneratedTuft {
  Tuft tuft;
  std::optional<std::int32_t> generatedBy;
};

//! The project with one attribute of tuft `id` set (not yet validated).
Project withTuftAttribute(const ProjectState& state, const Project& project, std::int32_t id,
                          const Attribute& attribute, nb::handle value) {
  const Json json = toJson(value);
  bool applied = false;
  Project edited = editTuft(project, id, [&](Tuft& t) { applied = applyTuft(t, attribute, json); });
  if (applied) return edited;
  // Read as the file reader reads it: the value is taken, or refused with the file's message.
  ProjectState at = state;
  at.project = project;
  const std::size_t index = tuftIndex(project, id);
  const Project parsed = parsedWith(at, "tufts", index, attribute.file, json);
  return updateTuft(project, parsed.tufts[index]);
}

Project withFillAttribute(const ProjectState& state, const Project& project, std::int32_t id,
                          const Attribute& attribute, nb::handle value) {
  const Json json = toJson(value);
  const std::size_t index = fillIndex(project, id);
  Fill fill = project.fills[index];
  if (!applyFill(fill, attribute, json)) {
    ProjectState at = state;
    at.project = project;
    fill = parsedWith(at, "fills", index, attribute.file, json).fills[index];
  }
  // A start or end that is no user tuft: the file format's message ("fills[0].start: no tuft
  // with id 9") rather than the edit's, which names no file.
  Project plain = project;
  plain.fills[index] = fill;
  validateProject(plain, state.source());
  return updateFill(project, fill);
}

Project withTuftAttributes(const ProjectState& state, Project project, std::int32_t id,
                           const nb::kwargs& attributes) {
  for (auto [key, value] : attributes)
    project =
        withTuftAttribute(state, project, id, tuftAttribute(nb::cast<std::string>(key)), value);
  return project;
}

std::shared_ptr<const Hairstyle> generated(ProjectState& state) {
  const std::shared_ptr<Head> head = headFor(state);
  if (state.hairstyle && state.hairstyleRevision == state.revision) return state.hairstyle;
  const Project project = state.project;
  auto result = std::make_shared<Hairstyle>();
  {
    // The generator reads only what was copied above: other Python threads may run.
    nb::gil_scoped_release unlocked;
    namingTheProject(state.source(), [&] { *result = expandHairstyle(project, *head->surface); });
  }
  state.hairstyle = result;
  state.hairstyleRevision = state.revision;
  return result;
}

std::string folderOf(const std::string& path) {
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  return folder.empty() ? "." : folder.string();
}

struct ProjectHandle {
  State state;
};

std::string signature(const char* name, const char* type, bool setter) {
  return setter ? std::string("def ") + name + "(self, value: " + type + ", /) -> None"
                : std::string("def ") + name + "(self, /) -> " + type;
}

const char* tuftType(const Attribute& a) {
  const std::string key = a.file;
  if (key == "points") return "numpy.typing.NDArray[numpy.float64]";
  if (key == "d" || key == "p") return "int";
  if (key == "profileCurve") return "list[float]";
  if (key == "flatness" || key == "twist") return "float";
  if (key == "curl") return "dict[str, object]";
  return "str";
}

const char* fillType(const Attribute& a) {
  const std::string key = a.file;
  if (key == "name") return "str";
  if (key == "random" || key == "resample" || key == "followScalp") return "bool";
  return "int";
}

// Signatures outlive the module's definition: they are kept here.
const char* kept(std::string text) {
  static std::vector<std::unique_ptr<std::string>> texts;
  texts.push_back(std::make_unique<std::string>(std::move(text)));
  return texts.back()->c_str();
}

} // namespace

void bindProject(nb::module_& m) {
  auto tuftClass = nb::class_<TuftHandle>(
      m, "Tuft",
      "A user tuft of a project (paper section 3), live: its attributes show the project as "
      "it is now, and setting one edits the project (validated with the project file's rules; "
      "a bad value raises ProjectError with the file format's message and changes nothing).");
  tuftClass.def_prop_ro(
      "id", [](const TuftHandle& h) { return h.tuft().id; }, "Unique id, >= 1.");
  tuftClass.def_prop_ro(
      "fill", [](const TuftHandle& h) { return h.tuft().fill; },
      "The fill that made it, for a baked tuft; None for a drawn one.");
  for (const Attribute& a : tuftAttributes()) {
    tuftClass.def_prop_rw(
        a.python, [&a](const TuftHandle& h) { return tuftValue(h.tuft(), a); },
        [&a](TuftHandle& h, nb::handle value) {
          h.state->commit(withTuftAttribute(*h.state, h.state->project, h.id, a, value));
        },
        nb::for_getter(nb::sig(kept(signature(a.python, tuftType(a), false)))),
        nb::for_setter(nb::sig(kept(signature(a.python, tuftType(a), true)))), a.doc);
  }
  tuftClass
      .def(
          "update",
          [](TuftHandle& h, const nb::kwargs& attributes) {
            h.state->commit(withTuftAttributes(*h.state, h.state->project, h.id, attributes));
          },
          "Sets several attributes in one edit (all or none): ``tuft.update(d=60, p=30)``.")
      .def(
          "move_point",
          [](TuftHandle& h, std::size_t index, std::array<double, 3> position) {
            const auto head = headFor(*h.state);
            h.state->commit(moveControlPoint(h.state->project, h.id, index,
                                             Vec3(position[0], position[1], position[2]),
                                             *head->surface));
          },
          "index"_a, "position"_a,
          "Moves control point ``index`` to ``position``; the root (index 0) stays on the "
          "scalp, where the ray from H towards ``position`` leaves the head.")
      .def(
          "__eq__",
          [](const TuftHandle& a, nb::handle other) -> nb::object {
            if (!nb::isinstance<TuftHandle>(other)) return nb::borrow(Py_NotImplemented);
            const TuftHandle& b = nb::cast<const TuftHandle&>(other);
            return nb::bool_(a.state == b.state && a.id == b.id);
          },
          nb::sig("def __eq__(self, other: object, /) -> bool"),
          "The same tuft of the same project.")
      .def("__hash__",
           [](const TuftHandle& h) { return std::hash<const void*>()(h.state.get()) ^ h.id; })
      .def("__repr__", [](const TuftHandle& h) {
        const Tuft& t = h.tuft();
        return "<tuft.Tuft " + std::to_string(t.id) + " \"" + t.name +
               "\": " + std::to_string(t.points.size()) + " points, d " + std::to_string(t.d) +
               ", p " + std::to_string(t.p) + ">";
      });

  auto fillClass = nb::class_<FillHandle>(
      m, "Fill",
      "A fill of a project: the generator between two tufts (paper section 4), live like "
      "Tuft.");
  fillClass.def_prop_ro(
      "id", [](const FillHandle& h) { return h.fill().id; }, "Unique id, >= 1.");
  for (const Attribute& a : fillAttributes()) {
    fillClass.def_prop_rw(
        a.python, [&a](const FillHandle& h) { return fillValue(h.fill(), a); },
        [&a](FillHandle& h, nb::handle value) {
          h.state->commit(withFillAttribute(*h.state, h.state->project, h.id, a, value));
        },
        nb::for_getter(nb::sig(kept(signature(a.python, fillType(a), false)))),
        nb::for_setter(nb::sig(kept(signature(a.python, fillType(a), true)))), a.doc);
  }
  fillClass.def("__repr__", [](const FillHandle& h) {
    const Fill& f = h.fill();
    return "<tuft.Fill " + std::to_string(f.id) + " \"" + f.name + "\": tufts " +
           std::to_string(f.start) + " to " + std::to_string(f.end) + ", m_W " +
           std::to_string(f.mW) + ", m_U " + std::to_string(f.mU) + ", m_D " +
           std::to_string(f.mD) + ">";
  });

  auto generatedClass = nb::class_<GeneratedTuft>(
      m, "GeneratedTuft",
      "A tuft of the generated hairstyle (Project.generate()): a read-only copy.");
  generatedClass.def_prop_ro(
      "id", [](const GeneratedTuft& g) { return g.tuft.id; }, "Its id in the swept mesh.");
  generatedClass.def_prop_ro(
      "generated_by", [](const GeneratedTuft& g) { return g.generatedBy; },
      "The fill that generated it; None for a user tuft.");
  for (const Attribute& a : tuftAttributes())
    generatedClass.def_prop_ro(
        a.python, [&a](const GeneratedTuft& g) { return tuftValue(g.tuft, a); },
        nb::sig(kept(signature(a.python, tuftType(a), false))), a.doc);
  generatedClass.def("__repr__", [](const GeneratedTuft& g) {
    return "<tuft.GeneratedTuft " + std::to_string(g.tuft.id) + " \"" + g.tuft.name + "\">";
  });

  nb::class_<ProjectHandle>(
      m, "Project",
      "A hairstyle: the head it grows on, its settings, its tufts and its fills (a "
      "``*.tuft.json`` project file, docs/project-format.md).")
      .def(
          "__init__",
          [](ProjectHandle* self, const std::string& name) {
            auto state = std::make_shared<ProjectState>();
            state->project.name = name;
            state->folder = ".";
            validateProject(state->project, state->source());
            new (self) ProjectHandle{state};
          },
          "name"_a = "",
          "A new, empty project on the builtin mannequin head with the paper's settings.")
      .def_static(
          "load",
          [](const std::filesystem::path& file) {
            const std::string path = file.string();
            auto state = std::make_shared<ProjectState>();
            state->project = loadProject(path);
            state->path = path;
            state->folder = folderOf(path);
            return ProjectHandle{state};
          },
          "path"_a,
          "Reads and validates a project file. Raises ProjectError naming the file, the JSON "
          "path and the reason.")
      .def_prop_ro(
          "path", [](const ProjectHandle& p) { return p.state->path; },
          "The file it was loaded from or last saved to (empty for a new project).")
      .def_prop_rw(
          "name", [](const ProjectHandle& p) { return p.state->project.name; },
          [](ProjectHandle& p, const std::string& name) {
            Project edited = p.state->project;
            edited.name = name;
            p.state->commit(std::move(edited));
          },
          "Shown in titles and written to exported files.")
      .def_prop_ro(
          "tufts",
          [](const ProjectHandle& p) {
            std::vector<TuftHandle> tufts;
            for (const Tuft& t : p.state->project.tufts) tufts.push_back({p.state, t.id});
            return tufts;
          },
          "The user tufts (drawn and baked), in project order.")
      .def_prop_ro(
          "fills",
          [](const ProjectHandle& p) {
            std::vector<FillHandle> fills;
            for (const Fill& f : p.state->project.fills) fills.push_back({p.state, f.id});
            return fills;
          },
          "The fills, in project order.")
      .def(
          "tuft",
          [](const ProjectHandle& p, std::int32_t id) {
            tuftIndex(p.state->project, id);
            return TuftHandle{p.state, id};
          },
          "id"_a, "The user tuft with this id (KeyError when there is none).")
      .def(
          "fill",
          [](const ProjectHandle& p, std::int32_t id) {
            fillIndex(p.state->project, id);
            return FillHandle{p.state, id};
          },
          "id"_a, "The fill with this id (KeyError when there is none).")
      .def_prop_ro(
          "settings",
          [](const ProjectHandle& p) {
            const ProjectSettings& s = p.state->project.settings;
            nb::dict d;
            d["f"] = s.f;
            d["diameter_scale"] = s.diameterScale;
            d["k"] = s.effectiveK();
            d["sides"] = s.sweep.sides;
            d["max_angle_degrees"] = s.sweep.maxAngleDegrees;
            d["radius_tolerance"] = s.sweep.radiusTolerance;
            d["min_samples_per_segment"] = s.sweep.minSamplesPerSegment;
            d["max_depth"] = s.sweep.maxDepth;
            return d;
          },
          nb::sig("def settings(self, /) -> dict[str, float | int]"),
          "The project's settings (a copy): f, diameter_scale, k (eq. 3), and the sweep's "
          "sides and sampling.")
      .def_prop_ro(
          "head_reference",
          [](const ProjectHandle& p) {
            const HeadReference& h = p.state->project.head;
            nb::dict d;
            d["builtin"] = h.builtin;
            d["path"] = h.path;
            d["up"] = h.up;
            d["front"] = h.front;
            d["transform"] = h.transform;
            d["center"] =
                h.center ? nb::cast(std::array<double, 3>{h.center->x, h.center->y, h.center->z})
                         : nb::none();
            return d;
          },
          nb::sig("def head_reference(self, /) -> dict[str, object]"),
          "The head as the file names it (builtin or path, up, front, transform, center).")
      .def_prop_rw(
          "head", [](ProjectHandle& p) { return headFor(*p.state); },
          [](ProjectHandle& p, std::shared_ptr<Head> head) {
            p.state->head = std::move(head);
            ++p.state->revision;
          },
          "The head the fills and the sweep use: the one the project file names, loaded on "
          "first use. Setting another one (a tuft.Head) changes this project in memory only; "
          "save() still writes the file's head reference.")
      .def(
          "add_tuft",
          [](ProjectHandle& p, nb::handle points, const nb::kwargs& attributes) {
            Tuft tuft;
            tuft.points = {Vec3(0, 0, 0), Vec3(0, 0, 1)}; // replaced by `points` below
            EditResult added = addTuft(p.state->project, tuft);
            Project edited = withTuftAttribute(*p.state, added.project, added.id,
                                               tuftAttribute("points"), points);
            edited = withTuftAttributes(*p.state, std::move(edited), added.id, attributes);
            p.state->commit(std::move(edited));
            return TuftHandle{p.state, added.id};
          },
          "points"_a, "attributes"_a,
          nb::sig("def add_tuft(self, points: object, **attributes: object) -> Tuft"),
          "Adds a user tuft with the next free id through the control points (n x 3), with "
          "any Tuft attributes as keywords: ``add_tuft(points, d=60, color=\"#a05030\")``.")
      .def(
          "delete_tuft",
          [](ProjectHandle& p, std::int32_t id) {
            EditResult result = deleteTuft(p.state->project, id);
            p.state->commit(std::move(result.project));
            return result.removedFills;
          },
          "id"_a,
          "Removes the user tuft and every fill that starts or ends at it; returns the ids "
          "of those fills.")
      .def(
          "duplicate_tuft",
          [](ProjectHandle& p, std::int32_t id) {
            EditResult result = duplicateTuft(p.state->project, id, *headFor(*p.state)->surface);
            p.state->commit(std::move(result.project));
            return TuftHandle{p.state, result.id};
          },
          "id"_a,
          "A copy of the tuft, turned 10 degrees about the vertical through H, root on the "
          "scalp, named \"<name> copy\".")
      .def(
          "mirror_tuft",
          [](ProjectHandle& p, std::int32_t id) {
            EditResult result = mirrorTuft(p.state->project, id, *headFor(*p.state)->surface);
            p.state->commit(std::move(result.project));
            return TuftHandle{p.state, result.id};
          },
          "id"_a, "The mirror image of the tuft in the head's plane x = H.x.")
      .def(
          "add_fill",
          [](ProjectHandle& p, std::int32_t start, std::int32_t end, const nb::kwargs& attributes) {
            Fill fill;
            fill.start = start;
            fill.end = end;
            // The file's message for an unknown tuft, as for a fill edited later.
            Project plain = p.state->project;
            fill.id = plain.nextFillId();
            plain.fills.push_back(fill);
            validateProject(plain, p.state->source());
            fill.id = 0;
            EditResult added = addFill(p.state->project, fill);
            Project edited = added.project;
            for (auto [key, value] : attributes)
              edited = withFillAttribute(*p.state, edited, added.id,
                                         fillAttribute(nb::cast<std::string>(key)), value);
            p.state->commit(std::move(edited));
            return FillHandle{p.state, added.id};
          },
          "start"_a, "end"_a, "attributes"_a,
          nb::sig("def add_fill(self, start: int, end: int, **attributes: object) -> Fill"),
          "Adds a fill between the user tufts ``start`` and ``end`` (the same id: once around "
          "the head) with any Fill attributes as keywords: ``add_fill(1, 2, m_w=40)``.")
      .def(
          "delete_fill",
          [](ProjectHandle& p, std::int32_t id) {
            p.state->commit(deleteFill(p.state->project, id));
          },
          "id"_a, "Removes the fill.")
      .def(
          "bake",
          [](ProjectHandle& p, std::optional<std::int32_t> fill) {
            const auto head = headFor(*p.state);
            p.state->commit(fill ? bakeFill(p.state->project, *fill, *head->surface)
                                 : bakeAllFills(p.state->project, *head->surface));
          },
          "fill"_a = nb::none(),
          "Replaces the fill (every fill, by default) by the tufts it generates, which keep "
          "the ids and names they have in the swept mesh.")
      .def(
          "generate",
          [](ProjectHandle& p) {
            const auto hairstyle = generated(*p.state);
            std::vector<GeneratedTuft> tufts;
            for (std::size_t i = 0; i < hairstyle->tufts.size(); ++i)
              tufts.push_back({hairstyle->tufts[i], hairstyle->generatingFill(i)});
            return tufts;
          },
          "Runs every fill (paper section 4): all tufts of the hairstyle, the user tufts "
          "first, then each fill's output in fill order (around, crown, neck). The GIL is "
          "released while the fills run.")
      .def(
          "fill_counts",
          [](ProjectHandle& p) {
            nb::list counts;
            for (const FillSummary& f : generated(*p.state)->fills) {
              nb::dict d;
              d["id"] = f.fillId;
              d["around"] = f.around;
              d["crown"] = f.crown;
              d["neck"] = f.neck;
              counts.append(d);
            }
            return counts;
          },
          nb::sig("def fill_counts(self) -> list[dict[str, int]]"),
          "How many tufts each fill generates: around the head (N, section 4.1), towards the "
          "crown and towards the neck (4.2).")
      .def(
          "sweep",
          [](ProjectHandle& p, std::optional<int> sides, std::optional<double> maxAngleDegrees,
             std::optional<double> radiusTolerance, std::optional<int> minSamplesPerSegment,
             std::optional<int> maxDepth, int threads) {
            // Options other than the file's are checked with the file's rules and messages.
            Project options = p.state->project;
            SweepOptions& sweep = options.settings.sweep;
            if (sides) sweep.sides = *sides;
            if (maxAngleDegrees) sweep.maxAngleDegrees = *maxAngleDegrees;
            if (radiusTolerance) sweep.radiusTolerance = *radiusTolerance;
            if (minSamplesPerSegment) sweep.minSamplesPerSegment = *minSamplesPerSegment;
            if (maxDepth) sweep.maxDepth = *maxDepth;
            validateProject(options, p.state->source());
            sweep.threads = threads;

            const auto hairstyle = generated(*p.state);
            const auto head = headFor(*p.state);
            HairMesh mesh;
            {
              nb::gil_scoped_release unlocked;
              namingTheProject(p.state->source(), [&] {
                sweepHairstyle(hairGeometry(hairstyle->tufts, options.settings), head->mesh.center,
                               options.settings.f, sweep, mesh);
              });
            }
            return wrapMesh(std::move(mesh), options.name, hairstyle);
          },
          nb::kw_only(), "sides"_a = nb::none(), "max_angle_degrees"_a = nb::none(),
          "radius_tolerance"_a = nb::none(), "min_samples_per_segment"_a = nb::none(),
          "max_depth"_a = nb::none(), "threads"_a = 0,
          nb::sig("def sweep(self, *, sides: int | None = None, max_angle_degrees: float | None "
                  "= None, radius_tolerance: float | None = None, min_samples_per_segment: int | "
                  "None = None, max_depth: int | None = None, threads: int = 0) -> Mesh"),
          "Sweeps every tuft of the generated hairstyle into one triangle mesh (paper section "
          "3), with the project's sweep settings or the ones given here (checked with the "
          "file's rules), on ``threads`` worker threads (0: every hardware thread). The GIL "
          "is released meanwhile. Returns a Mesh.")
      .def(
          "save",
          [](ProjectHandle& p, std::optional<std::filesystem::path> path) {
            ProjectState& s = *p.state;
            const std::string target = path ? path->string() : s.path;
            if (target.empty()) throw nb::value_error("a new project needs a path to be saved to");
            // A relative head path stays valid: it is made relative to the new folder.
            Project relocated = relocateProject(s.project, s.folder, target);
            saveProject(relocated, target);
            s.project = std::move(relocated);
            s.path = target;
            s.folder = folderOf(target);
          },
          "path"_a = nb::none(),
          "Writes the project file atomically (a temporary file renamed over the old one: "
          "the file holds the old project or the whole new one, whatever happens), to "
          "``path`` or where it was loaded from. Raises ProjectError for a project that "
          "would not load again, FileError when it cannot be written.")
      .def(
          "to_json", [](const ProjectHandle& p) { return serializeProject(p.state->project); },
          "The project file's text.")
      .def(
          "__eq__",
          [](const ProjectHandle& a, nb::handle other) -> nb::object {
            if (!nb::isinstance<ProjectHandle>(other)) return nb::borrow(Py_NotImplemented);
            const ProjectHandle& b = nb::cast<const ProjectHandle&>(other);
            return nb::bool_(a.state->project == b.state->project);
          },
          nb::sig("def __eq__(self, other: object, /) -> bool"),
          "Whether the projects are equal, setting for setting and tuft for tuft.")
      .def("__repr__", [](const ProjectHandle& p) {
        const Project& project = p.state->project;
        return "<tuft.Project \"" + project.name + "\": " + std::to_string(project.tufts.size()) +
               " tufts, " + std::to_string(project.fills.size()) + " fills>";
      });
}

} // namespace tuft::python
