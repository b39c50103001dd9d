#pragma once
// A program's instance written as a standard conic quadratic program, so that
// any conic solver (CVXOPT, Clarabel, ECOS, a pyramid QP) can be run on the
// very instances forcedist solves (docs/export.md):
//
//   minimize    ½ xᵀ P x + qᵀ x + c
//   subject to  A x = b
//               G x + s = h,  s ∈ R₊^l × Q³ × … × Q³
//
// (CVXOPT's coneqp form; Q³ = {(s0, s1, s2): ||(s1, s2)|| ≤ s0}). x is the
// program's variables in Program order and physical units; A's first six rows
// are the wrench rows (force, then moment about Program::momentPoint()), then
// the terms' equalities; G's first l rows are the linear inequalities (normal
// force bounds, friction pyramids' facets, terms' rows), then three rows per
// friction cone with s = (μ fz, fx, fy).
#include <ostream>
#include <string>

#include "forcedist/program.hpp"

namespace forcedist {

/// Why `program` has no such form (empty when it has): its objective must be
/// quadratic and its wrench rows linear.
std::string whyNotConic(const Program& program);

/// The first line of an export: the format's name and version, the
/// variables' names, and the sizes (n, A's rows, l, the cones).
void writeConicHeader(std::ostream& out, const Program& program, const std::string& stack);

/// The current instance of `program` as the members of a JSON object
/// ("moment_point", "P", "q", "c", "A", "b", "G", "h"; no braces), every matrix
/// as sparse triplets, P in full (both triangles). `workspace`: the program's
/// (makeWorkspace()).
std::string conicInstanceMembers(const Program& program, Program::Workspace& workspace);

}  // namespace forcedist
