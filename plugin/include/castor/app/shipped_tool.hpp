#pragma once
// castor's own helper scripts (tools/plot_run.py, tools/sweep_dask.py), found where castor's data
// is (core/data_paths.hpp): installed beside it (<datadir>/castor/NAME), or in the source tree a
// build tree's castor was built from (<source>/tools/NAME). So an installed castor runs its own
// copy from any folder, and a build tree's runs the checkout's, where an edit shows at once.

#include <string>
#include <vector>

namespace castor::app {

/// The places looked at for the script `name`, in order; empty when castor has no data folder.
std::vector<std::string> shippedToolPlaces(const std::string& name);

/// The first of shippedToolPlaces(name) that is a file; "" if none is.
std::string shippedToolPath(const std::string& name);

/// shippedToolPlaces(name) joined with " or ", for a message saying where it was looked for.
std::string shippedToolPlacesText(const std::string& name);

/// The Dask helper castor sweep and castor cfd run: CASTOR_SWEEP_DASK_HELPER if set, else the
/// shipped sweep_dask.py. InputError naming the variable or the places looked at if it is not there.
std::string sweepDaskHelper();

}  // namespace castor::app
