/*---------------------------------------------------------------------------*\
    compliantSpheres: the Jenkins & Berzi compliant-sphere rheology, pure C++.

    InputError
        The one error type of the core: a parameter outside its admissible
        range (MODEL.md "Symbols and inputs").  Its message names the
        parameter, the value given and the admissible range, in the same
        words as the Python reference:
            "<parameter> = <value> is out of range; admissible: <range> (<why>)"
\*---------------------------------------------------------------------------*/

#ifndef compliantSpheres_InputError_H
#define compliantSpheres_InputError_H

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>

namespace compliantSpheres
{

//- The shortest decimal text that reads back as the same double
//  ("0.7", not "0.69999999999999996"), "nan" and "inf" spelled out.
inline std::string formatNumber(double value)
{
    if (std::isnan(value)) return "nan";
    if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
    char text[32];
    for (int digits = 1; digits <= 17; ++digits)
    {
        std::snprintf(text, sizeof(text), "%.*g", digits, value);
        if (std::strtod(text, nullptr) == value) break;
    }
    return text;
}


class InputError
:
    public std::invalid_argument
{
    std::string parameter_;
    double value_;
    std::string valueText_;
    std::string admissibleRange_;
    std::string why_;

    static std::string message
    (
        const std::string& parameter,
        const std::string& valueText,
        const std::string& admissibleRange,
        const std::string& why
    )
    {
        std::string text =
            parameter + " = " + valueText
          + " is out of range; admissible: " + admissibleRange;
        if (!why.empty()) text += " (" + why + ")";
        return text;
    }

public:

    //- A numeric parameter out of range
    InputError
    (
        const std::string& parameter,
        double value,
        const std::string& admissibleRange,
        const std::string& why = ""
    )
    :
        std::invalid_argument
        (
            message(parameter, formatNumber(value), admissibleRange, why)
        ),
        parameter_(parameter),
        value_(value),
        valueText_(formatNumber(value)),
        admissibleRange_(admissibleRange),
        why_(why)
    {}

    //- A word-valued parameter out of range (effects, closure names);
    //  value() is then NaN and valueText() the word as given.
    InputError
    (
        const std::string& parameter,
        const std::string& valueText,
        const std::string& admissibleRange,
        const std::string& why = ""
    )
    :
        std::invalid_argument
        (
            message(parameter, "'" + valueText + "'", admissibleRange, why)
        ),
        parameter_(parameter),
        value_(std::numeric_limits<double>::quiet_NaN()),
        valueText_(valueText),
        admissibleRange_(admissibleRange),
        why_(why)
    {}

    const std::string& parameter() const { return parameter_; }
    double value() const { return value_; }
    const std::string& valueText() const { return valueText_; }
    const std::string& admissibleRange() const { return admissibleRange_; }
    const std::string& why() const { return why_; }
};


//- Marks the throwing helpers: out of line and cold, so that a check in a
//  hot loop compiles to a compare and a never-taken call.
#if defined(__GNUC__)
#define compliantSpheres_coldPath __attribute__((noinline, cold))
#else
#define compliantSpheres_coldPath
#endif

//- Throw InputError(parameter, value, range, why)
[[noreturn]] compliantSpheres_coldPath inline void throwInputError
(
    const char* parameter,
    double value,
    const char* admissibleRange,
    const char* why = ""
)
{
    throw InputError(parameter, value, admissibleRange, why);
}

} // End namespace compliantSpheres

#endif
