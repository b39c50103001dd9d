#include "forcedist/objective_term.hpp"

#include <stdexcept>

namespace forcedist {

int TermBinder::findContact(const std::string& name) const {
  const auto& list = contacts();
  for (size_t i = 0; i < list.size(); ++i)
    if (list[i].name() == name) return static_cast<int>(i);
  return -1;
}

int TermBinder::useContactForces(int contact_index) {
  if (contact_index < 0 || contact_index >= static_cast<int>(contacts().size()))
    throw std::out_of_range("contact index " + std::to_string(contact_index) + " out of range");
  const int offset = local_size_;
  local_size_ += contacts()[contact_index].numVariables();
  onContactForces(contact_index, offset);
  return offset;
}

ContactSlice TermBinder::bindContact(int contact_index) {
  ContactSlice slice;
  slice.offset = useContactForces(contact_index);
  const ContactModel& contact = contacts()[contact_index];
  slice.contact = contact_index;
  slice.num_forces = contact.numForces();
  slice.num_extras = contact.numVariables() - 3 * contact.numForces();
  return slice;
}

int TermBinder::addAuxiliary(const std::string& name) {
  const int offset = local_size_++;
  onAuxiliary(name, offset);
  return offset;
}

void TermBinder::addLinearConstraint(const std::vector<int>& indices,
                                     const std::vector<double>& coefficients,
                                     ConstraintSense sense, double rhs) {
  if (indices.size() != coefficients.size())
    throw std::invalid_argument("linear constraint: indices and coefficients differ in size");
  for (int i : indices)
    if (i < 0 || i >= local_size_)
      throw std::out_of_range("linear constraint uses local variable " + std::to_string(i) +
                              " that the term has not declared");
  onLinearConstraint(indices, coefficients, sense, rhs);
}

int TermBinder::addWrenchSlack(const std::string& name) {
  const int first = local_size_;
  for (const char* axis : {"fx", "fy", "fz", "nx", "ny", "nz"}) addAuxiliary(name + "." + axis);
  onWrenchSlack(first);
  return first;
}

std::shared_ptr<const TermBinding> ObjectiveTerm::bind(TermBinder& binder) const {
  std::shared_ptr<TermBinding> binding = doBind(binder);
  if (!binding) throw std::invalid_argument("the term gave no binding");
  binding->local_size_ = binder.localSize();
  if (binding->local_size_ <= 0) throw std::invalid_argument("the term uses no variables");
  return binding;
}

bool TermBinding::eval(const VectorXd& x_local, double& value, VectorXd* gradient, TermHessian* hessian,
                       TermWorkspace* workspace) const {
  if (local_size_ < 0 || x_local.size() != local_size_) return false;
  if (gradient && gradient->size() != local_size_) return false;
  if (hessian && hessian->localSize() != local_size_) return false;
  if (hessian) hessian->wrote_outside_ = false;
  if (!doEval(x_local, value, gradient, hessian, workspace)) return false;
  return !(hessian && hessian->wroteOutside());
}

TermHessian TermBinding::makeHessian() const {
  HessianPattern pattern;
  hessianPattern(pattern);
  return TermHessian(local_size_, pattern);
}

}  // namespace forcedist
