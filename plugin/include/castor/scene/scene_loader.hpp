#pragma once
// Reads and validates a scene (TOML). Every key is checked: unknown keys (with the nearest known
// key suggested), wrong types, NaN or infinite numbers, out-of-range values, a time step larger
// than the duration. Errors are castor::InputError naming the file (or the --set override) and
// the dotted key with its line. Whether the reference can step the scene stably is its own check
// (reference/step_stability.hpp), which callers run before simulating.

#include <string>
#include <vector>

#include "castor/scene/scene.hpp"

namespace castor::scene {

/// One "--set key=value" override: the value is parsed as a TOML value (1.5, true, [1, 2, 3],
/// "text"); a bare word that is not TOML is taken as a string.
struct Override {
  std::string key;
  std::string value;
};

Override parseOverride(const std::string& text);  // "a.b=value"; InputError if malformed

Scene loadScene(const std::string& path, const std::vector<Override>& overrides = {});

/// The line of the first dotted key of more than 64 parts in a TOML text (toml++ 3.3 recurses once
/// per part and overflows the stack at about 40,000), 0 if none. Every TOML text castor reads
/// (scenes, sweep files) is refused with such a key before toml++ sees it.
std::size_t lineOfOverlongDottedKey(const std::string& text);

/// What a TOML syntax error says, for a message: toml++'s description, except where it garbles a
/// quoted key given twice ("cannot redefine existing ..."), which is named from the line itself.
std::string tomlSyntaxMessage(const std::string& description, const std::string& text, std::size_t line);

/// One line saying which defaults the scene took (Scene::defaults_taken), for the command line to
/// print once per scene; "" if it took none. A scene written for an earlier castor loads with the
/// defaults of the keys added since, and this says which.
std::string defaultsNote(const Scene& scene);

/// One line naming the deprecated keys the scene gave, which change nothing (Scene::ignored_keys),
/// for the command line to print once per scene; "" if it gave none.
std::string ignoredKeysNote(const Scene& scene);

/// Same, from TOML text; relative paths in the scene resolve against `base_dir`.
Scene parseScene(const std::string& toml_text, const std::string& source_name, const std::string& base_dir,
                 const std::vector<Override>& overrides = {});

}  // namespace castor::scene
