#pragma once
//! \file project_validation.h
//! Internal to libtuft: the rules a project must follow (docs/project-format.md), shared by
//! parseProject (project_json.cpp, after each part has been read) and validateProject
//! (project_validation.cpp, on the structs), so that both report the same problem with the
//! same words: "<source>: <json path>: <reason>".

#include "tuft/project.h"

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <unordered_map>

namespace tuft::project_rules {

//! An inclusive range of integers.
struct IntRange {
  std::int64_t lo;
  std::int64_t hi;
};

// Every range is the one the consumers of the value accept (sweep.cpp's option checks, the
// integer parameters of the paper's sections 3 and 4), so that a project that loads can
// always be swept.
constexpr IntRange kParameterRange{1, 100}; //!< d, p (section 3), m_W, m_U, m_D (section 4)
constexpr IntRange kIdRange{1, std::numeric_limits<std::int32_t>::max()};
constexpr IntRange kSeedRange{0, std::numeric_limits<std::uint32_t>::max()};
constexpr IntRange kIntRange{std::numeric_limits<int>::min(), std::numeric_limits<int>::max()};
constexpr IntRange kSidesRange{3, 64};
constexpr IntRange kMinSamplesRange{1, 64};
constexpr IntRange kMaxDepthRange{0, 12};
constexpr IntRange kRigJointsRange{kMinRigJoints, kMaxRigJoints}; //!< rig.joints (rig_settings.h)

//! The "format" value of every project file.
constexpr const char* kFormatName = "tuft-project";

//! "path.key", or "key" at the top level.
std::string member(const std::string& path, const std::string& key);
//! "path[index]".
std::string element(const std::string& path, std::size_t index);
//! The text as a JSON string, cut to a readable length (json_io::describe).
std::string quoted(const std::string& text);
//! "<value> is outside lo..hi".
std::string outsideReason(const std::string& value, IntRange range);
//! "unknown format version <value> (this program reads 1)".
std::string versionReason(const std::string& value);

//! The reason for an integer outside its range.
using RangeReason = std::function<std::string(const std::string&, IntRange)>;

//! The semantic rules. Parts are checked in file order: version, name, head, settings, tufts,
//! fills, references, groups; tufts before the fills and groups that name them, and
//! head.center before the tufts' first points. Every check throws InvalidInput "<source>: <path>:
//! <reason>".
class Rules {
public:
  //! `baseDir`: the folder head.path is resolved against; empty: lexical checks only.
  Rules(std::string source, std::string baseDir);

  [[noreturn]] void fail(const std::string& path, const std::string& reason) const;

  void integer(std::int64_t value, IntRange range, const std::string& path,
               const RangeReason& reason = outsideReason) const;
  void finite(double value, const std::string& path) const;
  void positive(double value, const std::string& path) const;
  //! (0, high]
  void positiveUpTo(double value, double high, const std::string& path) const;
  //! [lo, hi], or [lo, hi) with openHigh; `range` is the range as the message shows it.
  void realRange(double value, double lo, double hi, const char* range, const std::string& path,
                 bool openHigh = false) const;
  void point(const Vec3& p, const std::string& path) const;
  void text(const std::string& value, const std::string& path) const;

  void version(int value) const;
  void projectName(const std::string& name) const;
  void head(const HeadReference& head);
  void settings(const ProjectSettings& settings) const;
  void tuftCount(std::size_t count) const;
  void fillCount(std::size_t count) const;
  void pointCount(std::size_t count, const std::string& path) const;
  void tuft(const Tuft& tuft, std::size_t index);
  //! The mirrorOf links (symmetry.h), once every tuft has been checked: each names another
  //! tuft of the project that names it back.
  void twins(const std::vector<Tuft>& tufts) const;
  void profileCurve(const Tuft& tuft, const std::string& path) const;
  void style(const TuftStyle& style, const std::string& path) const;
  void fill(const Fill& fill, std::size_t index);
  //! A "rig" object (settings.rig, tufts[i].rig, fills[i].rig) at `path`.
  void rig(const RigSettings& rig, const std::string& path) const;
  //! A "spring" object at `path`: the keys that are set (settings.spring has them all).
  void spring(const SpringOverrides& spring, const std::string& path) const;
  //! The "references" list (references.h; references.cpp): known views, one image per view.
  void references(const std::vector<ReferenceImage>& references) const;
  //! The number of groups (at most kMaxTufts).
  void groupCount(std::size_t count) const;
  //! The number of tufts of the group whose "tufts" is at `path` (at most kMaxTufts).
  void groupSize(std::size_t count, const std::string& path) const;
  //! The "groups" list (groups.h), once every tuft has been checked: ids >= 1 and unique, each
  //! member a tuft of the project, in one group at most and listed once.
  void groups(const std::vector<TuftGroup>& groups) const;

private:
  void identity(std::int32_t id, std::size_t index, const char* list,
                std::unordered_map<std::int32_t, std::size_t>& seen, const std::string& path);
  void tuftReference(std::int32_t id, const std::string& path) const;
  void builtinName(const std::string& name) const;
  void headPath(const std::string& text) const;
  void orientation(const std::string& up, const std::string& front) const;
  void transform(const std::array<double, 16>& m) const;

  std::string source_;
  std::string baseDir_;
  std::optional<Vec3> center_;
  std::unordered_map<std::int32_t, std::size_t> tuftIndex_;
  std::unordered_map<std::int32_t, std::size_t> fillIndex_;
};

} // namespace tuft::project_rules
