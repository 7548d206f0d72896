// /v1/boards: board designs saved by name, apart from any study, to start a
// new design from; listed by name, paged, overwritten or renamed, and deleted.
#include "service/api/handler_support.h"
#include "service/api/page_token.h"
#include "service/api/problem.h"
#include "service/api/routes.h"
#include "service/common/clock.h"

#include "schema/scenario_codec.h"

#include <variant>

namespace snowdem::service {
namespace {

using nlohmann::json;

json board_view(const BoardRow& b) {
    return {{"id", b.id},
            {"name", b.name},
            {"board", json::parse(b.board_json)},
            {"created_at", format_rfc3339(b.created_at)},
            {"links", {{"self", "/v1/boards/" + std::to_string(b.id)}}}};
}

json field_error(const std::string& pointer, const std::string& message) {
    return json::array({{{"pointer", pointer}, {"message", message}}});
}

/// The codec judges the board as the board of a single run; its pointers
/// ("/board/length_m") are made relative to the body ("/length_m").
json board_errors(const json& board) {
    const auto decoded = schema::decode_run_request(json{{"board", board}});
    json errors = json::array();
    for (const schema::FieldError& e : decoded.errors) {
        const std::string prefix = "/board";
        const bool inside = e.pointer.rfind(prefix, 0) == 0;
        errors.push_back({{"pointer", inside ? e.pointer.substr(prefix.size()) : e.pointer}, {"message", e.message}});
    }
    return errors;
}

/// The body of a POST or PUT as a board to keep: its name and canonical
/// text, or the 400/415/422 answer that refuses it.
std::variant<NewBoard, ApiResponse> board_to_keep(const ApiRequest& req) {
    if (auto r = require_json_body(req)) return *r;
    const json body = json::parse(req.body, nullptr, /*allow_exceptions=*/false);
    if (body.is_discarded())
        return problem(400, "malformed-json", "The request body is not valid JSON", "the body does not parse",
                       field_error("", "not valid JSON"));
    if (!body.is_object()) return validation_problem("the body must be a board object", field_error("", "expected an object"));
    // a saved board is found by its name: it must be given, not defaulted
    if (!body.contains("name") || !body["name"].is_string() || body["name"].get<std::string>().empty())
        return validation_problem("a saved board needs its name", field_error("/name", "give the board a name to save it under"));
    if (json errors = board_errors(body); !errors.empty())
        return validation_problem(std::to_string(errors.size()) + " field(s) are not valid; see errors", errors);
    return NewBoard{body["name"].get<std::string>(), body.dump()};
}

ApiResponse name_taken(const std::string& name, const std::string& what_to_do) {
    return problem(409, "board-exists", "A board of this name is saved already",
                   "a board named '" + name + "' is saved; " + what_to_do,
                   field_error("/name", "a board of this name is saved already"));
}

ApiResponse save_board(ServiceContext& ctx, const ApiRequest& req) {
    auto board = board_to_keep(req);
    if (auto* r = std::get_if<ApiResponse>(&board)) return *r;
    const NewBoard& b = std::get<NewBoard>(board);
    const auto saved = ctx.stores->acquire()->save_board(b);
    if (!saved) return name_taken(b.name, "overwrite it (PUT on its id), delete it first or choose another name");
    ApiResponse r = json_response(201, board_view(*saved));
    r.headers.emplace_back("Location", "/v1/boards/" + std::to_string(saved->id));
    return r;
}

/// PUT /v1/boards/{id}: the board in its place, under the name it gives (a rename).
ApiResponse replace_board(ServiceContext& ctx, const ApiRequest& req) {
    const auto id = parse_id(req.path_params.at(0));
    if (!id) return not_found("board '" + req.path_params.at(0) + "'");
    auto board = board_to_keep(req);
    if (auto* r = std::get_if<ApiResponse>(&board)) return *r;
    const NewBoard& b = std::get<NewBoard>(board);
    const BoardReplaced out = ctx.stores->acquire()->replace_board(*id, b);
    switch (out.kind) {
        case BoardReplaced::Kind::no_such_board: return not_found("board " + std::to_string(*id));
        case BoardReplaced::Kind::name_taken:
            return name_taken(b.name, "choose another name or delete that board first");
        case BoardReplaced::Kind::replaced: break;
    }
    return json_response(200, board_view(out.board));
}

ApiResponse list_boards(ServiceContext& ctx, const ApiRequest& req) {
    if (auto r = reject_unknown_query(req, {"name", "page_size", "page_token"})) return *r;
    BoardQuery q;
    if (auto s = req.query_param("name"); s && !s->empty()) q.name_contains = *s;
    const auto size = page_size(ctx, req);
    if (const auto* r = std::get_if<ApiResponse>(&size)) return *r;
    q.limit = std::get<int>(size);
    const std::string filter = json::array({"boards", q.name_contains.value_or("")}).dump();
    if (auto s = req.query_param("page_token"); s && !s->empty()) {
        const auto pos = decode_page_token(*s);
        if (!pos) return bad_parameter("page_token", "not a page token of this service");
        if (pos->filter != filter)
            return bad_parameter("page_token", "the token was made for another list or name; repeat the same name");
        q.offset = pos->after_id;
    }
    const BoardPage page = ctx.stores->acquire()->list_boards(q);
    json boards = json::array();
    for (const BoardRow& b : page.boards) boards.push_back(board_view(b));
    json body = {{"boards", boards}, {"next_page_token", nullptr}};
    if (page.next_offset) body["next_page_token"] = encode_page_token({*page.next_offset, filter});
    return json_response(200, body);
}

ApiResponse get_board(ServiceContext& ctx, const ApiRequest& req) {
    const auto id = parse_id(req.path_params.at(0));
    if (!id) return not_found("board '" + req.path_params.at(0) + "'");
    const auto board = ctx.stores->acquire()->get_board(*id);
    if (!board) return not_found("board " + std::to_string(*id));
    return json_response(200, board_view(*board));
}

ApiResponse delete_board(ServiceContext& ctx, const ApiRequest& req) {
    const auto id = parse_id(req.path_params.at(0));
    if (!id) return not_found("board '" + req.path_params.at(0) + "'");
    if (!ctx.stores->acquire()->delete_board(*id)) return not_found("board " + std::to_string(*id));
    ApiResponse r;
    r.status = 204;
    r.content_type.clear();
    return r;
}

}  // namespace

std::vector<Route> board_routes(ServiceContext& ctx) {
    ServiceContext* c = &ctx;
    return {
        {"POST", "/v1/boards", true, [c](const ApiRequest& r) { return save_board(*c, r); }},
        {"GET", "/v1/boards", false, [c](const ApiRequest& r) { return list_boards(*c, r); }},
        {"GET", "/v1/boards/{id}", false, [c](const ApiRequest& r) { return get_board(*c, r); }},
        {"PUT", "/v1/boards/{id}", true, [c](const ApiRequest& r) { return replace_board(*c, r); }},
        {"DELETE", "/v1/boards/{id}", true, [c](const ApiRequest& r) { return delete_board(*c, r); }},
    };
}

}  // namespace snowdem::service
