#pragma once
// Owning handles for the SUNDIALS objects the CVODE simulator uses: each frees its object with
// the matching SUNDIALS destructor, exactly once. No wrapping of the API beyond ownership.

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <memory>
#include <type_traits>

namespace leanguard::integrator::sundials {

struct ContextDeleter {
  void operator()(std::remove_pointer_t<SUNContext>* context) const {
    SUNContext raw = context;
    SUNContext_Free(&raw);
  }
};
struct VectorDeleter {
  void operator()(std::remove_pointer_t<N_Vector>* vector) const { N_VDestroy(vector); }
};
struct MatrixDeleter {
  void operator()(std::remove_pointer_t<SUNMatrix>* matrix) const { SUNMatDestroy(matrix); }
};
struct LinearSolverDeleter {
  void operator()(std::remove_pointer_t<SUNLinearSolver>* solver) const { SUNLinSolFree(solver); }
};
struct CvodeDeleter {
  void operator()(void* memory) const { CVodeFree(&memory); }
};

using Context = std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextDeleter>;
using Vector = std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter>;
using Matrix = std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixDeleter>;
using LinearSolver = std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, LinearSolverDeleter>;
using CvodeMemory = std::unique_ptr<void, CvodeDeleter>;

}  // namespace leanguard::integrator::sundials
