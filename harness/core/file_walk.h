// Finding input files under folders, one way for every command (cases for run,
// shaders for lint, submissions aside). Dotfiles and dot-folders are skipped:
// they hold tools' own files (.shadercheck-lint.yaml, .shadercheck-digests,
// .git), never cases or shaders. Folder symlinks are not followed, so a link
// cannot loop or lead the walk outside the tree it was given.
#pragma once
#include <functional>
#include <string>
#include <vector>

namespace sc {

// Regular files (or links to them) below `dir` for which `want(path)` is true,
// sorted by path. `dir` itself may be a dot-folder.
std::vector<std::string> walk_files(const std::string& dir, const std::function<bool(const std::string&)>& want);

}  // namespace sc
