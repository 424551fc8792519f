// propload_rt_flag_text: the flag bits of a lookup in words.
#include "flag_text.hpp"

#include "../include/propload/runtime.h"

#include <cstdio>
#include <string>

namespace propload::rt {

std::size_t describe_flags(unsigned flags, const char* const axis_names[4], char* text,
                           std::size_t capacity) {
    std::string words;
    const auto add = [&words](const std::string& part) {
        words += (words.empty() ? "" : "; ") + part;
    };
    for (int axis = 0; axis < 4; ++axis) {
        const std::string name = axis_names[axis];
        if (flags & PROPLOAD_RT_NAN(axis)) add(name + " is NaN");
        if (flags & PROPLOAD_RT_BELOW(axis)) add(name + " below the table's range");
        if (flags & PROPLOAD_RT_ABOVE(axis)) add(name + " above the table's range");
    }
    if (flags & PROPLOAD_RT_FLAGGED_POINT) add("a table point used was flagged by the solver");
    if (flags & PROPLOAD_RT_NO_TABLE) add("the file holds no such table, or bad arguments");
    if (words.empty()) words = "no flags";
    if (text && capacity > 0) std::snprintf(text, capacity, "%s", words.c_str());
    return words.size();
}

} // namespace propload::rt

extern "C" size_t propload_rt_flag_text(unsigned flags, int table, char* text, size_t capacity) {
    const char* axis_names[4] = {"J", "pitch", "alpha", table == 0 ? "beta" : "freq"};
    return propload::rt::describe_flags(flags, axis_names, text, capacity);
}
