#pragma once
//! \file presets.h
//! Presets (`*.tuft-preset.json`): a set of tufts and the fills between them, with their styles,
//! kept apart from any head so that they can be put into another hairstyle on another head.
//! Every length is stored in head units: a point p of the source head is kept as
//! q = (p - H) / s, where H is the head's reference point and s its size (presetHeadScale), and
//! inserted on a head with H' and s' at H' + s' q, each stroke then moved rigidly so that its
//! root lies on the new scalp (snapRootToScalp). The format is documented in
//! docs/presets.md.

#include "tuft/head.h"
#include "tuft/project.h"

#include <cstdint>
#include <string>
#include <vector>

namespace tuft {

//! The preset format version this library writes (and the newest it reads).
constexpr int kPresetFormatVersion = 1;

//! The `format` key of a preset file.
constexpr const char* kPresetFormatName = "tuft-preset";

//! Limits of a preset, enforced with a clear error: those of a project
//! (kMaxTufts, kMaxFills, kMaxControlPoints) and at most this many bytes in a file.
constexpr std::size_t kMaxPresetFileBytes = 16u << 20;

//! A preset: user tufts and fills whose lengths are in head units (see the file comment).
//! Ids are those of the source project; they only tie each fill to its two tufts, which are
//! always in the preset. Tufts carry no `fill` (a preset has no baked tufts).
struct Preset {
  int version = kPresetFormatVersion; //!< format version
  std::string name;                   //!< free text (shown by editors)
  std::vector<Tuft> tufts;            //!< points, keepOutside and rig.jointSpacing in head units
  std::vector<Fill> fills;            //!< keepOutside and rig.jointSpacing in head units
  bool operator==(const Preset& o) const;
};

//! The number of directions presetHeadScale measures along.
constexpr int kHeadScaleDirections = 17;

//! The size s of a head, for presets: the mean distance from H to the scalp
//! (HeadSurface::scalpPoint) along kHeadScaleDirections fixed directions where hair grows:
//! straight up (+Z), 8 directions 45 degrees above the horizontal and 8 horizontal ones, each
//! ring at azimuths 0, 45, ..., 315 degrees from +X. Directions that leave no scalp point are
//! left out; InvalidInput "<head name>: no scalp point around H to measure the head's size by"
//! when none has one.
double presetHeadScale(const HeadSurface& head);

//! A preset of the user tufts `tuftIds` of `project` (in project order, whatever the order of
//! `tuftIds`; a repeated id counts once) and of every fill whose start and end tufts are both
//! among them, their lengths divided into head units of `head` (H and presetHeadScale). The
//! tufts' `fill` is cleared, and so is a `mirrorOf` whose twin is not among them. InvalidInput
//! "tuft <id> is not a user tuft of the project" for an unknown id, "a preset needs at least one
//! tuft" for none.
Preset makePreset(const Project& project, const std::vector<std::int32_t>& tuftIds,
                  const HeadSurface& head, const std::string& name = "");

//! makePreset of every user tuft of `project` (and so every fill), named after the project:
//! a whole hairstyle (a bundled sample, say) as a preset.
Preset presetFromProject(const Project& project, const HeadSurface& head);

//! What insertPreset made.
struct PresetInsertion {
  Project project;                 //!< the project with the preset's tufts and fills appended
  std::vector<std::int32_t> tufts; //!< the new tufts' ids, in the preset's order
  std::vector<std::int32_t> fills; //!< the new fills' ids, in the preset's order
};

//! The preset's tufts and fills appended to `project` on `head`: each point H' + s' q (H' and
//! s' of `head`), each stroke moved rigidly so that its root lies on the scalp
//! (snapRootToScalp), the other lengths times s'. The tufts get the ids from
//! Project::nextTuftId on, the fills from Project::nextFillId on, in the preset's order, and
//! each fill's start and end are the new ids of its tufts, and each `mirrorOf` the new id of
//! its twin (cleared when the twin is not in the preset); names, styles and every other value
//! are kept. InvalidInput when a fill's start or end is not a tuft of the preset ("fill <id>:
//! start tuft <id> is not in the preset"), or the ids would pass the largest id a project
//! allows. The result is not validated (validateProject does that).
PresetInsertion insertPreset(const Project& project, const Preset& preset, const HeadSurface& head);

//! Parses and validates a preset from JSON text, with the project reader's rules for each tuft
//! and fill (parseProject) and its messages: InvalidInput "<source>: <json path>: <reason>".
Preset parsePreset(const std::string& json, const std::string& source);

//! Reads a preset file (at most kMaxPresetFileBytes): InvalidInput for a missing, unreadable or
//! bad file, "<path>: <what>, not a tuft preset (a .tuft-preset.json file)" for a recognised
//! foreign file (recogniseForeignFile).
Preset loadPreset(const std::string& path);

//! The preset as JSON text (pretty-printed, stable key order, numbers that read back exactly).
std::string serializePreset(const Preset& preset);

//! Writes the preset atomically (writeFileAtomically). It is validated first: InvalidInput,
//! and nothing written, when it would not load again.
void savePreset(const Preset& preset, const std::string& path);

} // namespace tuft
