#pragma once
//! \file project.h
//! The project file (`*.tuft.json`): the head, the settings, the tufts and the fills of one
//! hairstyle. Loading validates everything and reports the first problem with its JSON path
//! and the reason; saving is atomic (a temporary file renamed over the old one).
//! The format is documented in docs/project-format.md.

#include "tuft/profile.h"
#include "tuft/references.h"
#include "tuft/rig_settings.h"
#include "tuft/style.h"
#include "tuft/sweep.h"
#include "tuft/types.h"

#include <optional>
#include <string>
#include <vector>

namespace tuft {

//! The project format version this library writes (and the newest it reads).
constexpr int kProjectFormatVersion = 1;

//! Which head the hairstyle is on.
struct HeadReference {
  std::string builtin = "mannequin"; //!< name of a bundled head; empty when `path` is used
  std::string path;                  //!< head file relative to the project file's folder
  std::string up = "+z";             //!< the file's up axis (import orientation)
  std::string front = "-y";          //!< the direction the file's face looks
  std::array<double, 16> transform{
      1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}; //!< row-major 4x4 applied after orientation
  std::optional<Vec3> center; //!< H; unset = the head's own (builtin) or fitted (imported)
  bool operator==(const HeadReference& o) const;
};

//! Project-wide settings.
struct ProjectSettings {
  double f = 1.0;                       //!< burying distance of P_0 (world units)
  double diameterScale = 0.05;          //!< world diameter D = d * diameterScale
  std::optional<double> k;              //!< eq. 3 constant; unset = 1 / (D of a d = 50 tuft)
  SweepOptions sweep;                   //!< sides and sampling (threads are not saved)
  std::optional<RigSettings> rig;       //!< joint chains (rig.h); unset = no rig unless asked
  std::optional<SpringSettings> spring; //!< spring bones (spring.h); unset = SpringSettings{}
  //! The eq. 3 constant in force.
  double effectiveK() const { return k ? *k : 1.0 / (50.0 * diameterScale); }
  bool operator==(const ProjectSettings& o) const;
};

//! One tuft as the user made it.
struct Tuft {
  std::int32_t id = 0;                         //!< unique among tufts, >= 1
  std::string name;                            //!< free text
  std::vector<Vec3> points;                    //!< control points S_1..S_n, n >= 2
  int d = 50;                                  //!< max diameter, 1..100
  int p = 50;                                  //!< max-diameter position, 1..100
  ProfileShape profile = ProfileShape::Smooth; //!< rise and fall of the diameter
  Color color;                                 //!< colour
  std::optional<std::int32_t> fill;            //!< the fill that made it, for baked tufts
  std::vector<double> profileCurve;            //!< ProfileShape::Curve's values (docs/styles.md)
  TuftStyle style;                             //!< cross-section, twist and curl
  //! Keep the stroke outside the head by this margin (world units; docs/method.md, "Keeping
  //! hair outside the head"); unset = the stroke as drawn, the paper's behaviour.
  std::optional<double> keepOutside;
  std::optional<RigSettings> rig;        //!< overrides the fill's and the hairstyle's rig
  std::optional<SpringOverrides> spring; //!< overrides the fill's and the hairstyle's spring
  //! The id of its mirror twin (tuft/symmetry.h), which names this tuft back; unset = none.
  std::optional<std::int32_t> mirrorOf;
  bool operator==(const Tuft& o) const;
};

//! Which way round the head a fill goes from T_A to T_B, seen from above (+Z); the span of
//! eq. 1-3 is measured that way (docs/generator.md, "Direction").
enum class FillDirection : std::uint8_t {
  CounterClockwise, //!< the paper's rule (4.1): counter-clockwise seen from +Z
  Clockwise,        //!< the other way round
  Shorter,          //!< whichever way has the smaller azimuth turn (a tie: counter-clockwise)
};
//! The file format's name of a direction: "counterclockwise", "clockwise", "shorter".
const char* fillDirectionName(FillDirection direction);
//! The direction with that name (as fillDirectionName writes it), or nullopt.
std::optional<FillDirection> fillDirectionFromName(const std::string& name);

//! A live generator between two tufts (paper section 4).
struct Fill {
  std::int32_t id = 0;      //!< unique among fills, >= 1
  std::string name;         //!< free text
  std::int32_t start = 0;   //!< id of T_A
  std::int32_t end = 0;     //!< id of T_B (== start: once around the head)
  int mW = 50;              //!< density around the head, 1..100
  int mU = 1;               //!< density towards the crown, 1..100
  int mD = 1;               //!< density towards the neck, 1..100
  bool random = false;      //!< random jitter of the roots (4.3)
  std::uint32_t seed = 1;   //!< seed of the jitter
  bool resample = false;    //!< resample T_A and T_B to one point count when they differ
  bool followScalp = false; //!< crown and neck tufts keep each point's height above the scalp
                            //!< (instead of the paper's rigid rotation about H)
  FillDirection direction = FillDirection::CounterClockwise; //!< which way round from T_A
  std::optional<double> keepOutside;     //!< the generated tufts' Tuft::keepOutside; unset = off
  std::optional<RigSettings> rig;        //!< the generated tufts' rig (over the hairstyle's)
  std::optional<SpringOverrides> spring; //!< the generated tufts' spring (over the hairstyle's)
  bool operator==(const Fill& o) const;
};

//! A named group of user tufts (tuft/groups.h): shown together in an editor's list, hidden and
//! locked together there. Groups change nothing the project makes.
struct TuftGroup {
  std::int32_t id = 0;             //!< unique among groups, >= 1
  std::string name;                //!< free text
  std::vector<std::int32_t> tufts; //!< ids of user tufts, each in one group at most
  bool hidden = false;             //!< not drawn (nor picked) in an editor's view
  bool locked = false;             //!< not picked nor edited in an editor's view
  bool operator==(const TuftGroup& o) const;
};

//! A whole hairstyle.
struct Project {
  int version = kProjectFormatVersion;    //!< format version
  std::string name;                       //!< shown in titles, written to exported files
  HeadReference head;                     //!< the head
  ProjectSettings settings;               //!< settings
  std::vector<Tuft> tufts;                //!< user tufts (and baked ones)
  std::vector<Fill> fills;                //!< generators
  std::vector<ReferenceImage> references; //!< pictures shown behind the head (references.h)
  std::vector<TuftGroup> groups;          //!< groups of user tufts (groups.h); written when any
  bool operator==(const Project& o) const;

  const Tuft* findTuft(std::int32_t id) const;
  const Fill* findFill(std::int32_t id) const;
  std::int32_t nextTuftId() const;
  std::int32_t nextFillId() const;
  const TuftGroup* findGroup(std::int32_t id) const;
  std::int32_t nextGroupId() const;
};

//! Parses and validates a project from JSON text. `source` names it in messages; `baseDir`
//! is the folder relative head paths are resolved against (empty: no file checks).
//! Throws InvalidInput with "<source>: <json path>: <reason>".
Project parseProject(const std::string& json, const std::string& source,
                     const std::string& baseDir = "");

//! A file picked by mistake for a project, told by its first bytes: `what` names it ("a PNG
//! picture"); `mesh` is set for the head formats (.ply, .stl, .vtp), which a head import reads.
struct ForeignFile {
  std::string what;
  bool mesh = false;
};

//! What the file starting with `start` is when it is one of the files most often picked by
//! mistake (pictures, meshes, exported hair, documents and archives); nothing otherwise.
std::optional<ForeignFile> recogniseForeignFile(const std::string& start);

//! Reads, parses and validates a project file. InvalidInput for a missing or bad file, and
//! "<path>: <what>, not a tuft project (a .tuft.json file)" for a recognised foreign file.
Project loadProject(const std::string& path);

//! The project as JSON text (pretty-printed, stable key order).
std::string serializeProject(const Project& project);

//! Writes the project atomically: a temporary file in the same folder, flushed, then
//! renamed over `path`. On failure (IoError) the old file is untouched. The project is
//! validated first (validateProject without file checks): InvalidInput, and nothing written,
//! when it would not load again.
void saveProject(const Project& project, const std::string& path);

//! Checks every rule that parseProject checks, on an in-memory project (for editors), with
//! the same messages. `baseDir` as for parseProject (empty: head.path is checked only
//! lexically).
void validateProject(const Project& project, const std::string& source = "project",
                     const std::string& baseDir = "");

//! The sweep input of one user tuft under the project's settings.
TuftGeometry tuftGeometry(const Tuft& tuft, const ProjectSettings& settings);

//! Limits, enforced with a clear error.
constexpr std::size_t kMaxControlPoints = 1000; //!< per tuft
constexpr std::size_t kMaxTufts = 100000;       //!< per project (user and generated)
constexpr std::size_t kMaxFills = 100000;       //!< per project (each makes tufts of kMaxTufts)

} // namespace tuft
