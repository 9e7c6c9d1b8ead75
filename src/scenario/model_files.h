// SPDX-License-Identifier: MIT
// The model files (MJCF) a scenario names, identified by content: every resolved scenario.json
// records the SHA-256 of each model it used under provenance.model_sha256 ({field path: hex}),
// and loading such a file warns when a model no longer matches (see WarnIfModelsChanged).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace armbench {

// Lowercase hex SHA-256 of the file's bytes. Throws InputError naming `origin` when the file
// cannot be read.
std::string Sha256OfFile(const std::string& path, const std::string& origin);
// Lowercase hex SHA-256 of `bytes`.
std::string Sha256Hex(const std::string& bytes);

// A model field of a scenario document: its field path ("model", "controller.nominal.model",
// "observers[2].nominal.model") and where it sits in the JSON.
struct ModelField {
  std::string path;
  nlohmann::json::json_pointer pointer;
};

// Every model field of `doc` that holds a non-empty string.
std::vector<ModelField> ModelFields(const nlohmann::json& doc);

// {field path: SHA-256} of every model file `s` uses (the plant's and each non-empty nominal).
nlohmann::json ModelHashes(const Scenario& s);

// When the scenario file `s` was loaded from is a result's scenario.json (it carries
// provenance.model_sha256), prints one warning line on stderr for each model that has changed
// since: "armbench: warning: FILE: FIELD: model PATH changed since this result was made ...".
// A field the user overrode with --set is not checked (it no longer names the recorded model).
// A warning, not an error: the rerun is a valid run of the model as it is now (its own
// scenario.json records the new hash), and changing a model on purpose is a normal thing to do;
// what must not happen is that the change goes unnoticed.
void WarnIfModelsChanged(const Scenario& s);

// The plugin libraries `s` loaded, for provenance.plugins: [{path, sha256, version}] in load
// order.
nlohmann::json PluginHashes(const Scenario& s);

// The same warning as WarnIfModelsChanged for each library of provenance.plugins whose file
// no longer has the recorded SHA-256: "armbench: warning: FILE: plugin PATH changed ...".
void WarnIfPluginsChanged(const Scenario& s);

}  // namespace armbench
