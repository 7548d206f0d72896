#include "service/api/problem.h"

namespace snowdem::service {

const char* status_title(int status) {
    switch (status) {
        case 400: return "Bad Request";
        case 401: return "Unauthorized";
        case 403: return "Forbidden";
        case 404: return "Not Found";
        case 405: return "Method Not Allowed";
        case 406: return "Not Acceptable";
        case 409: return "Conflict";
        case 413: return "Content Too Large";
        case 415: return "Unsupported Media Type";
        case 422: return "Unprocessable Content";
        case 429: return "Too Many Requests";
        case 500: return "Internal Server Error";
        case 503: return "Service Unavailable";
        default: return status >= 500 ? "Server Error" : "Client Error";
    }
}

ApiResponse problem(int status, const std::string& type_slug, const std::string& title,
                    const std::string& detail, const nlohmann::json& errors) {
    nlohmann::json body = {
        {"type", "https://snowdem.dev/problems/" + type_slug},
        {"title", title},
        {"status", status},
        {"detail", detail},
    };
    if (!errors.is_null()) body["errors"] = errors;
    ApiResponse r;
    r.status = status;
    r.content_type = kProblemContentType;
    // replace: a detail may quote invalid UTF-8 from the request
    r.body = body.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
    return r;
}

ApiResponse validation_problem(const std::string& detail, const nlohmann::json& errors) {
    return problem(422, "validation", "The request body is not a valid scenario", detail, errors);
}

ApiResponse json_response(int status, const nlohmann::json& body, bool compact) {
    ApiResponse r;
    r.status = status;
    r.body = body.dump(compact ? -1 : 2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
    return r;
}

}  // namespace snowdem::service
