#pragma once
// Decodes the structure of a study document (shared settings, snow, bed, run,
// boards, sweep, compare) into a solver::Study; each object's leaf keys go
// through FieldDecoder. Cross-field rules are study_checks.h's.
#include "field_decoder.h"
#include "study_layout.h"

#include "solver/scenario.h"

#include <nlohmann/json.hpp>

#include <string>

namespace snowdem::schema {

class StudyDecoder : public FieldDecoder {
public:
    /// The shared settings at `at.scenario`; with_boards, also the boards, sweep and compare of a study file.
    void study(const nlohmann::json& doc, const StudyLayout& at, solver::Study& s, bool with_boards);
    /// One board at `ptr`; true when it added no error.
    bool board(const nlohmann::json& doc, const std::string& ptr, solver::BoardDesign& b);

private:
    void snow(const nlohmann::json& doc, const std::string& ptr, solver::SnowParams& out);
    void flex(const nlohmann::json& doc, const std::string& ptr, solver::BoardFlex& out);
    void run(const nlohmann::json& doc, const StudyLayout& at, solver::RunParams& run);
    void sweep(const nlohmann::json& doc, solver::Study& s);
    void decide_on(const nlohmann::json& list, const std::string& ptr, solver::CompareParams& c);
    void compare(const nlohmann::json& doc, solver::CompareParams& c);
    void boards(const nlohmann::json& doc, solver::Study& s);
};

}  // namespace snowdem::schema
