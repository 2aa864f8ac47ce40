// output.hpp: writers for a run's folder: history.csv, cracks.csv, summary.json.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ecs/cracks.hpp"
#include "tools/lib/uniaxial_test.hpp"

namespace gf {

void write_history_csv(const std::filesystem::path& file, const std::vector<HistoryRow>& rows);
void write_cracks_csv(const std::filesystem::path& file, const std::vector<CrackRecord>& cracks);
void write_json(const std::filesystem::path& file, const nlohmann::json& j);

}  // namespace gf
