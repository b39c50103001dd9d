#pragma once
// Reads a URDF's XML before DART does, so that a bad model fails with the file,
// the line and the element at fault (DART's loader only prints to stderr and
// returns null).
#include <map>
#include <string>

namespace forcedist::dart_robot {

/// Resolves a URDF resource URI (package://NAME/…, file://…, absolute or
/// relative to the URDF's folder) to an absolute path; empty when a package is
/// unknown.
std::string resolveResource(const std::string& uri, const std::string& urdf_dir,
                            const std::map<std::string, std::string>& packages);

/// Throws ConfigError "URDF:line: <element name='…'>: what" on: an unreadable
/// file, malformed XML, no <robot>, a link or joint without a unique name, a
/// joint whose parent or child link is not defined, a joint type forcedist
/// cannot take (only revolute, continuous, prismatic and fixed below the
/// root), a link with two parents or no single root, and a mesh file that
/// cannot be found.
void checkUrdf(const std::string& urdf_path, const std::map<std::string, std::string>& packages);

}  // namespace forcedist::dart_robot
