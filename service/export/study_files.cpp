#include "service/export/study_files.h"

#include "schema/results_codec.h"
#include "schema/scenario_codec.h"
#include "solver/study.h"
#include "solver/version.h"

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace snowdem::service {

void write_text_file(const std::string& path, const std::string& text) {
    const std::string tmp = path + ".tmp";
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        out << text;
        out.close();
        if (!out) throw std::runtime_error("cannot write " + path);
    }
    std::filesystem::rename(tmp, path);
}

StudyFiles::StudyFiles(std::string directory, const solver::Study& study)
    : directory_(std::move(directory)), study_(study) {
    std::filesystem::create_directories(directory_);
    write_summary("running", "", 0);
}

std::string StudyFiles::run_directory(const std::string& board, int bed_index) const {
    std::string dir = directory_ + "/" + board;
    if (study_.bed_count > 1) dir += "/bed-" + std::to_string(bed_index + 1);
    std::filesystem::create_directories(dir);
    return dir;
}

void StudyFiles::add(solver::RunRecord run) {
    const std::string ts = schema::timeseries_csv(run), av = schema::averages_csv(run),
                      pp = schema::pressure_profile_csv(run);
    const std::string dir = run_directory(run.board_name, run.bed_index);
    write_text_file(dir + "/timeseries.csv", ts);
    write_text_file(dir + "/averages.csv", av);
    write_text_file(dir + "/pressure_profile.csv", pp);
    if (study_.bed_count > 1 && run.bed_index == 0) {
        write_text_file(directory_ + "/" + run.board_name + "/timeseries.csv", ts);
        write_text_file(directory_ + "/" + run.board_name + "/averages.csv", av);
        write_text_file(directory_ + "/" + run.board_name + "/pressure_profile.csv", pp);
    }
    runs_.push_back(std::move(run));
    write_summary("running", "", 0);
}

void StudyFiles::fail(const std::string& error) { write_summary("failed", error, 0); }

void StudyFiles::finish(double wall_s) { write_summary("succeeded", "", wall_s); }

void StudyFiles::write_summary(const std::string& status, const std::string& error, double wall_s) const {
    nlohmann::json doc;
    doc["study"] = study_.name;
    doc["status"] = status;
    if (!error.empty()) doc["error"] = error;
    doc["version"] = kVersion;
    doc["wall_s"] = wall_s;
    doc["scenario"] = schema::encode_study(study_);
    nlohmann::json runs = nlohmann::json::array();
    for (const auto& r : runs_) {
        nlohmann::json j = schema::encode_summary(r.summary);
        j["board"] = r.board_name;
        j["bed"] = r.bed_index + 1;
        j["pressure_profile"] = schema::encode_pressure_profile(r.pressure);
        runs.push_back(j);
    }
    doc["runs"] = runs;
    doc["table"] = schema::encode_table(solver::study_table(study_, runs_));
    doc["comparisons"] = schema::encode_comparisons(solver::compare_boards(study_, runs_));
    doc["interval_level"] = solver::comparison_level(study_);
    doc["sweep"] = schema::encode_sweep(study_, solver::sweep_responses(study_, runs_));
    write_text_file(directory_ + "/summary.json", doc.dump(2) + "\n");
}

}  // namespace snowdem::service
