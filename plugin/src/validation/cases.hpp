#pragma once
// The case lists of `castor validate`, one function per kind of reference value (suite.cpp joins them).

#include <vector>

#include "castor/validation/suite.hpp"

namespace castor::validation {

std::vector<Case> closedFormCases();    // closed_form_cases.cpp
std::vector<Case> mujocoCases();        // mujoco_cases.cpp (fails with a message when built without MuJoCo)
std::vector<Case> publishedCases();     // published_cases.cpp
std::vector<Case> webAddedMassCases();  // web_added_mass_cases.cpp
std::vector<Case> cfdDataCases();       // cfd_data_cases.cpp

}  // namespace castor::validation
