/*---------------------------------------------------------------------------*\
Application
    compliantSpheresEvaluate

Description
    Evaluate the compliant-sphere rheology (MODEL.md) for a CSV table of
    states with the pure C++ core alone (no OpenFOAM libraries needed).  The
    CSV contract is the Python CLI's (`compliant-spheres evaluate`):

    Input columns (header row; any order):
        phi, shear_rate, rho_p, sigma, e, mu          required
        div_u (default 0), kn (needed with compliance), beta0 (default 0),
        phic (default from the model), effects (default all: `all`, `none`
        or names joined by `+`), radial, restitution (names of the core's
        closure tables, default their first rows)    optional, may be empty
    Output: the input columns as given, then
        T, p, s, ratio, L, regime, collision_frequency, pPrime, Gamma
    in full double precision (%.17g); `nan` for inadmissible points (rigid
    spheres at phi >= phic), whose regime is spelled `inadmissible`.

    A bad file, header or row is reported as `<input>: <reason>` with its
    1-based data row number; an admissible state whose result overflows
    double precision is such an error too (never a NaN result).  The run then
    exits with status 2 (as every bad argument) and writes no output file
    (the table is written to a temporary file that is renamed only when every
    row passed).  A UTF-8 byte-order mark is skipped, blank lines are not
    rows, a NUL byte makes the file not a CSV file.

Usage
    compliantSpheresEvaluate -input states.csv -output results.csv
    compliantSpheresEvaluate -help
\*---------------------------------------------------------------------------*/

#include "compliantSpheres.H"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <sys/stat.h>
#include <unistd.h>

namespace
{

const char* const programName = "compliantSpheresEvaluate";

//- The columns of the CSV contract, in the Python CLI's order
const char* const inputColumns[] =
{
    "phi", "shear_rate", "div_u", "kn", "rho_p", "sigma", "e", "mu",
    "beta0", "phic", "effects", "radial", "restitution"
};
const int nInputColumns = 13;

enum Column
{
    phiColumn, shearRateColumn, divUColumn, knColumn, rhoPColumn, sigmaColumn,
    eColumn, muColumn, beta0Column, phicColumn, effectsColumn, radialColumn,
    restitutionColumn
};

const Column requiredColumns[] =
    {phiColumn, shearRateColumn, rhoPColumn, sigmaColumn, eColumn, muColumn};

const char* const outputColumns =
    "T,p,s,ratio,L,regime,collision_frequency,pPrime,Gamma";


void printUsage(std::FILE* stream)
{
    std::fprintf
    (
        stream,
        "Usage: %s -input states.csv -output results.csv\n"
        "       %s -help\n"
        "\n"
        "Evaluate the compliant-sphere rheology (Jenkins & Berzi) for every row of\n"
        "a CSV table of states, with the same columns as `compliant-spheres evaluate`.\n"
        "\n"
        "Input columns (header row, any order):\n"
        "  required: phi, shear_rate [1/s], rho_p [kg/m^3], sigma [m], e, mu\n"
        "  optional (may be absent or empty):\n"
        "    div_u [1/s]   default 0 (simple shear)\n"
        "    kn [N/m]      contact stiffness; needed when compliance is on\n"
        "    beta0         default 0\n"
        "    phic          default: from mu (friction on) or 0.634\n"
        "    effects       all (default), none, or names joined by '+' from\n"
        "                  pairDistribution, friction, correlation, compliance,\n"
        "                  contactNetwork\n"
        "    radial        %s (the first is the default)\n"
        "    restitution   %s (the first is the default)\n"
        "Output: the input columns as given, then\n"
        "  %s\n"
        "printed with %%.17g; nan where the point is inadmissible (rigid spheres\n"
        "at phi >= phic).\n"
        "\n"
        "A bad row stops the run with its row number (1-based data row) and the\n"
        "reason; the exit status is then 1 and no output file is written.\n",
        programName, programName,
        compliantSpheres::closureNames(compliantSpheres::radialDistributions).c_str(),
        compliantSpheres::closureNames(compliantSpheres::effectiveRestitutions).c_str(),
        outputColumns
    );
}


//- A bad input: the message is printed after the input's name, exit status 2
struct TableError : public std::runtime_error
{
    explicit TableError(const std::string& message)
    :
        std::runtime_error(message)
    {}
};


std::string rowPrefix(long row)
{
    return "row " + std::to_string(row) + ": ";
}


std::string trimmed(const std::string& text)
{
    const char* blanks = " \t\r\n";
    const std::string::size_type first = text.find_first_not_of(blanks);
    if (first == std::string::npos) return std::string();
    const std::string::size_type last = text.find_last_not_of(blanks);
    return text.substr(first, last - first + 1);
}


//- Split one CSV record (RFC 4180 quoting: "a,b" and "" inside quotes).
//  Returns false on an unterminated quote.
bool splitRecord(const std::string& line, std::vector<std::string>& fields)
{
    fields.clear();
    std::string field;
    bool quoted = false;
    for (std::string::size_type i = 0; i < line.size(); ++i)
    {
        const char c = line[i];
        if (quoted)
        {
            if (c == '"')
            {
                if (i + 1 < line.size() && line[i + 1] == '"')
                {
                    field += '"';
                    ++i;
                }
                else
                {
                    quoted = false;
                }
            }
            else
            {
                field += c;
            }
        }
        else if (c == '"')
        {
            quoted = true;
        }
        else if (c == ',')
        {
            fields.push_back(field);
            field.clear();
        }
        else
        {
            field += c;
        }
    }
    fields.push_back(field);
    return !quoted;
}


//- A number column: empty gives the default; text that is not a number
//  throws TableError naming the column
double numberField
(
    const std::string& text,
    const char* column,
    double defaultValue,
    long row
)
{
    const std::string value = trimmed(text);
    if (value.empty()) return defaultValue;
    errno = 0;
    char* end = nullptr;
    const double number = std::strtod(value.c_str(), &end);
    if (end == value.c_str() || *end != '\0')
    {
        throw TableError
        (
            rowPrefix(row) + column + " = '" + value + "' is not a number"
        );
    }
    return number;
}


//- The parameters that define one model; consecutive rows that share them
//  share the Model (its constructor validates and precomputes)
struct ModelKey
{
    double kn, rhoP, sigma, e, mu, beta0, phic;
    std::string effects, radial, restitution;

    static bool same(double a, double b)
    {
        return a == b || (std::isnan(a) && std::isnan(b));
    }

    bool operator==(const ModelKey& other) const
    {
        return
            same(kn, other.kn) && same(rhoP, other.rhoP)
         && same(sigma, other.sigma) && same(e, other.e) && same(mu, other.mu)
         && same(beta0, other.beta0) && same(phic, other.phic)
         && effects == other.effects && radial == other.radial
         && restitution == other.restitution;
    }
};


//- The CSV column of a core parameter, when the names differ
const char* columnOfParameter(const std::string& parameter)
{
    if (parameter == "shearRate") return "shear_rate";
    if (parameter == "divU") return "div_u";
    if (parameter == "rhoP") return "rho_p";
    if (parameter == "radialDistribution") return "radial";
    if (parameter == "effectiveRestitution") return "restitution";
    return nullptr;
}


std::string describe(const compliantSpheres::InputError& error, long row)
{
    std::string text = "row " + std::to_string(row);
    const char* column = columnOfParameter(error.parameter());
    if (column) text += std::string(" (column ") + column + ")";
    return text + ": " + error.what();
}


void appendNumber(std::string& line, double value);


//- An admissible state must give finite numbers: an overflow is an error
//  naming the row and the state as written (the Python reader's message)
void requireFinite
(
    const compliantSpheres::Result& result,
    const std::string& shearRate,
    const std::string& divU,
    long row
)
{
    if (result.regime == compliantSpheres::Regime::inadmissible) return;
    const std::pair<const char*, double> values[] =
    {
        {"T", result.T}, {"p", result.p}, {"s", result.s},
        {"ratio", result.ratio}, {"L", result.L},
        {"collision_frequency", result.collisionFrequency},
        {"pPrime", result.pPrime}, {"Gamma", result.Gamma}
    };
    for (const auto& value : values)
    {
        if (!std::isfinite(value.second))
        {
            std::string number;
            appendNumber(number, value.second);
            const std::string div = trimmed(divU).empty() ? "0" : trimmed(divU);
            throw TableError
            (
                rowPrefix(row) + value.first + " = " + number.substr(1)
              + " at shear_rate = " + trimmed(shearRate) + ", div_u = " + div
              + ": the state is beyond what the model can represent in double"
                " precision; admissible: states whose stresses stay finite"
                " (|shear_rate|, |div_u| far below 1e150/sigma 1/s)"
            );
        }
    }
}


void appendNumber(std::string& line, double value)
{
    line += ',';
    if (std::isnan(value))
    {
        line += "nan";
        return;
    }
    char text[40];
    std::snprintf(text, sizeof(text), "%.17g", value);
    line += text;
}


//- Evaluate every row of the input text; returns the output text
std::string evaluateTable(std::istream& input, long& nRows)
{
    using namespace compliantSpheres;

    std::string line;
    long lineNumber = 1;
    if (!std::getline(input, line))
    {
        throw TableError("the input is empty (a header row is needed)");
    }
    // A NUL byte: a binary file, not text (the same test as the Python reader)
    auto requireText = [&lineNumber](const std::string& text)
    {
        if (text.find('\0') != std::string::npos)
        {
            throw TableError
            (
                "line " + std::to_string(lineNumber)
              + " holds a NUL byte: not a text CSV file"
            );
        }
    };
    requireText(line);
    if (line.size() >= 3 && line.compare(0, 3, "\xEF\xBB\xBF") == 0)
    {
        line.erase(0, 3);                                   // UTF-8 byte-order mark
    }
    if (!line.empty() && line[line.size() - 1] == '\r') line.erase(line.size() - 1);

    std::vector<std::string> fields;
    if (!splitRecord(line, fields))
    {
        throw TableError("header: unterminated quote");
    }
    const std::size_t nFields = fields.size();

    // Map every header column to a contract column
    int position[nInputColumns];
    for (int c = 0; c < nInputColumns; ++c) position[c] = -1;
    std::string unknown;
    for (std::size_t i = 0; i < nFields; ++i)
    {
        const std::string name = trimmed(fields[i]);
        int found = -1;
        for (int c = 0; c < nInputColumns; ++c)
        {
            if (name == inputColumns[c]) found = c;
        }
        if (found < 0)
        {
            unknown += (unknown.empty() ? "" : ", ") + ("'" + name + "'");
        }
        else if (position[found] >= 0)
        {
            throw TableError("header: column " + name + " is given twice");
        }
        else
        {
            position[found] = static_cast<int>(i);
        }
    }
    std::string known;
    for (int c = 0; c < nInputColumns; ++c)
    {
        known += (c ? ", " : "") + std::string(inputColumns[c]);
    }
    if (!unknown.empty())
    {
        throw TableError("header: unknown column(s) " + unknown + "; known: " + known);
    }
    std::string missing;
    for (const Column column : requiredColumns)
    {
        if (position[column] < 0)
        {
            missing += (missing.empty() ? "" : ", ") + std::string(inputColumns[column]);
        }
    }
    if (!missing.empty())
    {
        throw TableError("header: missing column(s) " + missing);
    }

    std::string output = line + "," + outputColumns + "\n";

    ModelKey previousKey;
    std::unique_ptr<Model> model;

    nRows = 0;
    while (std::getline(input, line))
    {
        ++lineNumber;
        requireText(line);
        if (!line.empty() && line[line.size() - 1] == '\r') line.erase(line.size() - 1);
        if (line.empty()) continue;                         // blank lines are not rows
        const long row = ++nRows;

        if (!splitRecord(line, fields))
        {
            throw TableError(rowPrefix(row) + "unterminated quote");
        }
        if (fields.size() != nFields)
        {
            throw TableError
            (
                rowPrefix(row) + "has " + std::to_string(fields.size())
              + " fields, the header has " + std::to_string(nFields)
            );
        }

        const double nan = std::numeric_limits<double>::quiet_NaN();
        auto text = [&](Column column) -> std::string
        {
            return position[column] < 0 ? std::string() : fields[position[column]];
        };
        auto number = [&](Column column, double defaultValue) -> double
        {
            return numberField(text(column), inputColumns[column], defaultValue, row);
        };

        for (const Column column : requiredColumns)
        {
            if (trimmed(text(column)).empty())
            {
                throw TableError
                (
                    rowPrefix(row) + "missing value for " + inputColumns[column]
                );
            }
        }

        const double phi = number(phiColumn, nan);
        const double shearRate = number(shearRateColumn, nan);
        const double divU = number(divUColumn, 0);

        ModelKey key;
        key.kn = number(knColumn, nan);
        key.rhoP = number(rhoPColumn, nan);
        key.sigma = number(sigmaColumn, nan);
        key.e = number(eColumn, nan);
        key.mu = number(muColumn, nan);
        key.beta0 = number(beta0Column, 0);
        key.phic = number(phicColumn, nan);
        key.effects = trimmed(text(effectsColumn));
        key.radial = trimmed(text(radialColumn));
        key.restitution = trimmed(text(restitutionColumn));

        try
        {
            if (!model || !(key == previousKey))
            {
                model.reset();
                Material material;
                material.sigma = key.sigma;
                material.rhoP = key.rhoP;
                material.e = key.e;
                material.mu = key.mu;
                material.beta0 = key.beta0;
                material.kn = key.kn;
                material.phic = key.phic;
                model.reset
                (
                    new Model
                    (
                        material, Effects::parse(key.effects),
                        Closures::select(key.radial, key.restitution)
                    )
                );
                previousKey = key;
            }

            const Result result = model->evaluate(phi, shearRate, divU);
            requireFinite(result, text(shearRateColumn), text(divUColumn), row);

            output += line;
            appendNumber(output, result.T);
            appendNumber(output, result.p);
            appendNumber(output, result.s);
            appendNumber(output, result.ratio);
            appendNumber(output, result.L);
            output += ',';
            output += regimeName(result.regime);
            appendNumber(output, result.collisionFrequency);
            appendNumber(output, result.pPrime);
            appendNumber(output, result.Gamma);
            output += '\n';
        }
        catch (const InputError& error)
        {
            throw TableError(describe(error, row));
        }
    }
    if (input.bad())
    {
        throw TableError("reading the input failed");
    }
    return output;
}


//- Write text to path through a temporary file in the same directory and
//  rename it, so that a failed run leaves no (partial) output file
void writeAtomically(const std::string& path, const std::string& text)
{
    std::string pattern = path + ".XXXXXX";
    std::vector<char> name(pattern.begin(), pattern.end());
    name.push_back('\0');
    const int descriptor = mkstemp(name.data());
    if (descriptor < 0)
    {
        throw TableError
        (
            "cannot create a temporary file beside " + path + ": "
          + std::strerror(errno)
        );
    }
    std::FILE* file = fdopen(descriptor, "w");
    bool ok = file != nullptr;
    if (ok)
    {
        ok = std::fwrite(text.data(), 1, text.size(), file) == text.size();
        ok = (std::fclose(file) == 0) && ok;
    }
    else
    {
        close(descriptor);
    }
    if (ok)
    {
        // mkstemp makes the file 0600; give it the usual permissions
        const mode_t mask = umask(0);
        umask(mask);
        chmod(name.data(), 0666 & ~mask);
        ok = std::rename(name.data(), path.c_str()) == 0;
    }
    if (!ok)
    {
        const std::string reason = std::strerror(errno);
        std::remove(name.data());
        throw TableError("cannot write " + path + ": " + reason);
    }
}

} // End anonymous namespace


int main(int argc, char* argv[])
{
    std::string inputPath;
    std::string outputPath;
    for (int i = 1; i < argc; ++i)
    {
        const std::string argument = argv[i];
        if (argument == "-help" || argument == "--help" || argument == "-h")
        {
            printUsage(stdout);
            return 0;
        }
        if
        (
            (argument == "-input" || argument == "--input"
          || argument == "-output" || argument == "--output")
         && i + 1 < argc
        )
        {
            (argument.find("input") != std::string::npos ? inputPath : outputPath) =
                argv[++i];
            continue;
        }
        std::fprintf
        (
            stderr, "%s: error: unexpected argument '%s'\n\n", programName,
            argument.c_str()
        );
        printUsage(stderr);
        return 2;
    }
    if (inputPath.empty() || outputPath.empty())
    {
        std::fprintf
        (
            stderr, "%s: error: -input and -output are both required\n\n",
            programName
        );
        printUsage(stderr);
        return 2;
    }

    try
    {
        std::ifstream input(inputPath.c_str(), std::ios::binary);
        if (!input)
        {
            throw TableError
            (
                std::string("cannot read: ") + std::strerror(errno)
            );
        }
        long nRows = 0;
        const std::string output = evaluateTable(input, nRows);
        writeAtomically(outputPath, output);
        std::fprintf
        (
            stderr, "%s: evaluated %ld states into %s\n", programName, nRows,
            outputPath.c_str()
        );
    }
    catch (const TableError& error)
    {
        std::fprintf
        (
            stderr, "%s: error: %s: %s\n", programName, inputPath.c_str(),
            error.what()
        );
        return 2;
    }
    catch (const std::exception& error)
    {
        std::fprintf(stderr, "%s: error: %s\n", programName, error.what());
        return 2;
    }
    return 0;
}
