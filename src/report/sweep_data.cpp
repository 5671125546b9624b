#include "report/sweep_data.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "report/text_out.h"

namespace paprsek {

SweepFamily sweepFamily(const std::string& level) {
    if (level == "reference") return SweepFamily::Reference;
    if (level == "impostor") return SweepFamily::Impostor;
    if (level.rfind("uv:", 0) == 0) return SweepFamily::UvSphere;
    if (level == "auto" || (level.size() > 2 && level.compare(level.size() - 2, 2, "px") == 0))
        return SweepFamily::PixelError;
    return SweepFamily::Icosphere;
}

const char* sweepFamilyTitle(SweepFamily f) {
    switch (f) {
        case SweepFamily::Reference:
            return "reference trace";
        case SweepFamily::Icosphere:
            return "icosphere";
        case SweepFamily::UvSphere:
            return "UV sphere";
        case SweepFamily::PixelError:
            return "pixel-error LOD";
        case SweepFamily::Impostor:
            return "impostor";
    }
    return "";
}

std::string sweepLevelLabel(const std::string& level) {
    switch (sweepFamily(level)) {
        case SweepFamily::Reference:
            return "trace";
        case SweepFamily::Icosphere:
            return level.size() == 1 ? "level " + level : level + " tri/sphere";
        case SweepFamily::UvSphere:
            return "UV " + level.substr(3);
        case SweepFamily::PixelError:
            return level == "auto" ? "auto" : level.substr(0, level.size() - 2) + " px error";
        case SweepFamily::Impostor:
            return "impostor";
    }
    return level;
}

const char* const kSweepCsvHeader =
    "level,mode,triangles,id_ms,readback_ms,cpu_ms,total_ms,wrong_id_pixels,fallback_pixels,"
    "retraced_pixels,psnr_db,max_error";

std::string sweepCsvLine(const SweepRow& r) {
    std::ostringstream s;
    s << r.level << "," << r.mode << "," << r.triangles << "," << std::fixed << std::setprecision(3)
      << r.idMs << "," << r.readbackMs << "," << r.cpuMs << "," << r.totalMs << "," << r.wrongIds
      << "," << r.fallback << "," << r.retraced << ",";
    if (std::isinf(r.psnr))
        s << "inf";
    else
        s << std::setprecision(2) << r.psnr;
    s << "," << r.maxError;
    return s.str();
}

std::vector<SweepRow> readSweepCsv(const std::string& path) {
    std::ifstream in(path);
    std::string line;
    if (!std::getline(in, line) || line != kSweepCsvHeader)
        throw Error("sweep: " + path + " is not a sweep CSV");
    std::vector<SweepRow> rows;
    while (std::getline(in, line)) {
        std::vector<std::string> f;
        std::stringstream ls(line);
        for (std::string item; std::getline(ls, item, ',');) f.push_back(item);
        if (f.size() != 12) continue;  // a line cut short by an interruption
        SweepRow r;
        try {
            r.level = f[0];
            r.mode = f[1];
            r.triangles = std::stoull(f[2]);
            r.idMs = std::stod(f[3]);
            r.readbackMs = std::stod(f[4]);
            r.cpuMs = std::stod(f[5]);
            r.totalMs = std::stod(f[6]);
            r.wrongIds = std::stoull(f[7]);
            r.fallback = std::stoull(f[8]);
            r.retraced = std::stoull(f[9]);
            r.psnr = f[10] == "inf" ? INFINITY : std::stod(f[10]);
            r.maxError = std::stoi(f[11]);
        } catch (const std::logic_error&) {
            continue;  // a line cut short inside a number
        }
        rows.push_back(r);
    }
    return rows;
}

std::string sweepJson(const SweepInfo& info, const std::vector<SweepRow>& rows) {
    std::ostringstream o;
    o << "{\n  \"scene\": " << jsonString(info.scene)
      << ",\n  \"machine\": " << jsonString(info.machine)
      << ",\n  \"command\": " << jsonString(info.command) << ",\n  \"width\": " << info.width
      << ",\n  \"height\": " << info.height << ",\n  \"frames\": " << info.frames
      << ",\n  \"psnr_null_means\": \"identical to the reference\",\n  \"rows\": [\n";
    for (size_t i = 0; i < rows.size(); ++i) {
        const SweepRow& r = rows[i];
        o << "    {\"level\": " << jsonString(r.level) << ", \"mode\": " << jsonString(r.mode)
          << ", \"triangles\": " << r.triangles << ", \"id_ms\": " << jsonNumber(r.idMs)
          << ", \"readback_ms\": " << jsonNumber(r.readbackMs)
          << ", \"cpu_ms\": " << jsonNumber(r.cpuMs) << ", \"total_ms\": " << jsonNumber(r.totalMs)
          << ", \"wrong_id_pixels\": " << r.wrongIds << ", \"fallback_pixels\": " << r.fallback
          << ", \"retraced_pixels\": " << r.retraced << ", \"psnr_db\": " << jsonNumber(r.psnr)
          << ", \"max_error\": " << r.maxError << "}" << (i + 1 < rows.size() ? "," : "") << "\n";
    }
    o << "  ]\n}\n";
    return o.str();
}

std::vector<SweepRow> readSweepJson(const std::string& path, SweepInfo& info) {
    std::ifstream in(path);
    if (!in) throw Error("report: cannot read " + path);
    try {
        const nlohmann::json j = nlohmann::json::parse(in);
        info.scene = j.at("scene").get<std::string>();
        info.machine = j.value("machine", std::string());
        info.command = j.value("command", std::string());
        info.width = j.at("width").get<int>();
        info.height = j.at("height").get<int>();
        info.frames = j.at("frames").get<int>();
        std::vector<SweepRow> rows;
        for (const nlohmann::json& e : j.at("rows")) {
            SweepRow r;
            auto number = [&](const char* key) {
                const nlohmann::json& v = e.at(key);
                return v.is_null() ? double(INFINITY) : v.get<double>();
            };
            r.level = e.at("level").get<std::string>();
            r.mode = e.at("mode").get<std::string>();
            r.triangles = e.at("triangles").get<std::size_t>();
            r.idMs = number("id_ms");
            r.readbackMs = number("readback_ms");
            r.cpuMs = number("cpu_ms");
            r.totalMs = number("total_ms");
            r.wrongIds = e.at("wrong_id_pixels").get<std::size_t>();
            r.fallback = e.at("fallback_pixels").get<std::size_t>();
            r.retraced = e.at("retraced_pixels").get<std::size_t>();
            r.psnr = number("psnr_db");
            r.maxError = e.at("max_error").get<int>();
            rows.push_back(r);
        }
        return rows;
    } catch (const nlohmann::json::exception& e) {
        throw Error("report: " + path + " is not a sweep's JSON (" + e.what() + ")");
    }
}

std::vector<SweepSeries> sweepSeries(const std::vector<SweepRow>& rows) {
    std::map<std::pair<SweepFamily, std::string>, std::vector<const SweepRow*>> groups;
    for (const SweepRow& r : rows) groups[{sweepFamily(r.level), r.mode}].push_back(&r);
    std::vector<SweepSeries> out;
    for (auto& [key, list] : groups) {
        std::stable_sort(list.begin(), list.end(), [](const SweepRow* a, const SweepRow* b) {
            if (a->triangles != b->triangles) return a->triangles < b->triangles;
            return a->level < b->level;
        });
        out.push_back({key.first, key.second, std::move(list)});
    }
    return out;
}

}  // namespace paprsek
