#include "report_json.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace grade {
namespace {

using Json = nlohmann::ordered_json;

Json submission_json(const SubmissionResult& r)
{
    Json points = Json::object();
    for (const TaskResult& task : r.tasks)
        points[task.task] = task.points;
    Json tasks = Json::array();
    for (const TaskResult& task : r.tasks) {
        Json lost = Json::array();
        for (const LostCheck& check : task.lost)
            lost.push_back({ { "test", check.test }, { "points", check.points }, { "gate", check.gate },
                { "reason", check.reason } });
        tasks.push_back({ { "task", task.task }, { "points", task.points }, { "max", task.max },
            { "crashed", task.crashed }, { "abnormal", task.abnormal }, { "lost", lost } });
    }
    return { { "file", r.file }, { "points", points }, { "total", r.total }, { "sheet_total", r.sheet_total },
        { "passed", r.passed }, { "compiled", r.compiled }, { "compile_error", r.compile_error },
        { "findings", r.findings }, { "tasks", tasks } };
}

SubmissionResult submission_from(const Json& j)
{
    SubmissionResult r;
    r.file = j.at("file").get<std::string>();
    r.total = j.at("total").get<double>();
    r.sheet_total = j.at("sheet_total").get<double>();
    r.passed = j.at("passed").get<bool>();
    r.compiled = j.at("compiled").get<bool>();
    r.compile_error = j.at("compile_error").get<std::string>();
    r.findings = j.at("findings").get<std::vector<std::string>>();
    for (const Json& t : j.at("tasks")) {
        TaskResult task;
        task.task = t.at("task").get<std::string>();
        task.points = t.at("points").get<double>();
        task.max = t.at("max").get<double>();
        task.crashed = t.at("crashed").get<bool>();
        task.abnormal = t.at("abnormal").get<std::string>();
        for (const Json& lost : t.at("lost"))
            task.lost.push_back({ lost.at("test").get<std::string>(), lost.at("points").get<double>(),
                lost.at("gate").get<bool>(), lost.at("reason").get<std::string>() });
        r.tasks.push_back(task);
    }
    return r;
}

} // namespace

std::string json_report(const std::vector<SubmissionResult>& results, const SimilarityReport* similarity)
{
    Json submissions = Json::array();
    for (const SubmissionResult& r : results)
        submissions.push_back(submission_json(r));
    Json report = { { "submissions", submissions } };
    if (similarity && similarity->checked) {
        Json pairs = Json::array();
        for (const SimilarPair& pair : similarity->pairs)
            pairs.push_back({ { "file_a", pair.file_a.string() }, { "file_b", pair.file_b.string() },
                { "percent", pair.percent }, { "archived", pair.archived } });
        report["similar_pairs"] = pairs;
    }
    return report.dump(2) + "\n";
}

std::vector<SubmissionResult> read_json_report(const std::filesystem::path& file)
{
    std::ifstream in(file);
    if (!in)
        throw std::runtime_error(file.string() + ": cannot read");
    try {
        const Json report = Json::parse(in);
        if (report.contains("similar_pairs"))
            throw std::runtime_error("holds a similarity check; compare the merged batch instead (--similarity)");
        std::vector<SubmissionResult> results;
        for (const Json& submission : report.at("submissions"))
            results.push_back(submission_from(submission));
        return results;
    } catch (const nlohmann::json::exception& error) {
        throw std::runtime_error(file.string() + ": not a report of grade --json: " + error.what());
    } catch (const std::runtime_error& error) {
        throw std::runtime_error(file.string() + ": " + error.what());
    }
}

std::string cache_record(const SubmissionResult& result)
{
    Json record = submission_json(result);
    record.erase("file");
    record["build_seconds"] = result.build_seconds;
    record["isolation"] = result.isolation;
    return record.dump(2) + "\n";
}

SubmissionResult read_cache_record(const std::string& record, const std::string& file)
{
    try {
        Json j = Json::parse(record);
        j["file"] = file;
        SubmissionResult result = submission_from(j);
        result.build_seconds = j.at("build_seconds").get<double>();
        result.isolation = j.at("isolation").get<std::string>();
        return result;
    } catch (const nlohmann::json::exception& error) {
        throw std::runtime_error(std::string("not a record of the grader's cache: ") + error.what());
    }
}

} // namespace grade
