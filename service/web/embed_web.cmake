# Generates a C++ file holding the page's static files as WebFile records.
# Inputs: FILES (paths separated by '|'), BASE (the folder the names are relative to;
# files outside it keep their own name), OUTPUT.
string(REPLACE "|" ";" files "${FILES}")
set(body "")
foreach(f IN LISTS files)
  file(RELATIVE_PATH name "${BASE}" "${f}")
  if(name MATCHES "^\\.\\./")
    get_filename_component(name "${f}" NAME)
  endif()
  if(name MATCHES "\\.html$")
    set(type "text/html; charset=utf-8")
  elseif(name MATCHES "\\.js$")
    set(type "text/javascript; charset=utf-8")
  elseif(name MATCHES "\\.css$")
    set(type "text/css; charset=utf-8")
  elseif(name MATCHES "\\.json$")
    set(type "application/schema+json")
  elseif(name MATCHES "\\.svg$")
    set(type "image/svg+xml")
  else()
    message(FATAL_ERROR "no content type for web file ${name}")
  endif()
  file(READ "${f}" text)
  if(text MATCHES "\\)snowdem_web\"")
    message(FATAL_ERROR "${name} holds the raw-string delimiter )snowdem_web\"")
  endif()
  string(APPEND body "        {\"${name}\", \"${type}\", R\"snowdem_web(${text})snowdem_web\"},\n")
endforeach()
file(WRITE "${OUTPUT}.tmp"
"// Generated from service/web/static by service/web/embed_web.cmake. Do not edit.
#include \"service/web/web_files.h\"

namespace snowdem::service {

const std::vector<WebFile>& embedded_web_files() {
    static const std::vector<WebFile> files = {
${body}    };
    return files;
}

}  // namespace snowdem::service
")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
