#include "scanpath/io/json.hpp"

#include <catch2/catch.hpp>

using scanpath::io::Json;

TEST_CASE("Json: ordered keys, escapes, numbers", "[io]") {
    Json j;
    j["b"] = 1;
    j["a"] = 0.1;
    j["s"] = "q\"\n";
    j["n"] = nullptr;
    j["arr"].push_back(true);
    j["arr"].push_back(2.5);
    j["b"] = 2; // overwrite keeps position
    CHECK(j.dump(0) == "{\"b\":2,\"a\":0.1,\"s\":\"q\\\"\\n\",\"n\":null,\"arr\":[true,2.5]}\n");
    Json e = Json::object();
    CHECK(e.dump() == "{}\n");
}
