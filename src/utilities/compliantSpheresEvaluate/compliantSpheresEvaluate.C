/*---------------------------------------------------------------------------*\
Application
    compliantSpheresEvaluate

Description
    The test oracle of the pure C++ core: evaluates the compliant-sphere
    rheology (MODEL.md) for a CSV table of states, with no OpenFOAM library.
    The CSV contract is the Python CLI's (`compliant-spheres evaluate`,
    python/compliant_spheres/table.py): the same columns, defaults, output
    and messages, so that an outside reference can check both codes.

    Input columns: the table `columns` below (header row, any order);
    closures and effects are named as in the core's tables.  Output: the
    input line as given, then the table `outputs` (%.17g, `nan` where the
    point is inadmissible).  A bad file, header or row is reported as
    `<input>: <reason>` naming the 1-based data row; so is an admissible
    state whose result overflows double precision (never a NaN result).
    The run then exits with status 2 (as every bad argument) and writes no
    output file (a temporary file is renamed only when every row passed).

Usage
    compliantSpheresEvaluate -input states.csv -output results.csv
    compliantSpheresEvaluate -help
\*---------------------------------------------------------------------------*/

#include "compliantSpheres.H"
#include "CsvReader.H"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <sys/stat.h>
#include <unistd.h>

namespace
{

using namespace compliantSpheres;

const char* const programName = "compliantSpheresEvaluate";

//- The input columns, in the Python CLI's order.  The first three are the
//  state (phi, u', div u), the last seven words; the others set a Material
//  field (an empty cell keeps the Material's default).
struct Column
{
    const char* name;
    bool required;
    double Material::* field;
    const char* parameter;      // the core's name for it, where it differs
};

const Column columns[] =
{
    {"phi", true, nullptr, nullptr},
    {"shear_rate", true, nullptr, "shearRate"},
    {"div_u", false, nullptr, "divU"},           // default 0: simple shear
    {"kn", false, &Material::kn, nullptr},
    {"rho_p", true, &Material::rhoP, "rhoP"},
    {"sigma", true, &Material::sigma, nullptr},
    {"e", true, &Material::e, nullptr},
    {"mu", true, &Material::mu, nullptr},
    {"beta0", false, &Material::beta0, nullptr},
    {"phic", false, &Material::phic, nullptr},
    {"effects", false, nullptr, nullptr},        // default all
    {"radial", false, nullptr, radialDistributionKeyword},
    {"restitution", false, nullptr, effectiveRestitutionKeyword},
    {"correlation", false, nullptr, correlationLengthKeyword},
    {"critical", false, nullptr, criticalVolumeFractionKeyword},
    {"preset", false, nullptr, presetKeyword},                // default: the first preset
    {"network", false, nullptr, networkStressRatioKeyword},
    {"onset", false, nullptr, networkOnsetKeyword},
};
const int nColumns = sizeof(columns)/sizeof(columns[0]);
const int nWords = 8;
const int firstWord = nColumns - nWords;

//- The output columns; the regime (no number) is spelt by name
struct Output
{
    const char* name;
    double Result::* value;
};

const Output outputs[] =
{
    {"T", &Result::T}, {"p", &Result::p}, {"s", &Result::s},
    {"ratio", &Result::ratio}, {"L", &Result::L}, {"regime", nullptr},
    {"collision_frequency", &Result::collisionFrequency},
    {"pPrime", &Result::pPrime}, {"Gamma", &Result::Gamma},
};


std::string joined(const std::vector<std::string>& names)
{
    std::string text;
    for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
    return text;
}


std::string outputHeader()
{
    std::string text;
    for (const Output& output : outputs) text += (text.empty() ? "" : ",") + std::string(output.name);
    return text;
}


void printUsage(std::FILE* stream)
{
    std::vector<std::string> required, optional;
    for (const Column& column : columns)
    {
        (column.required ? required : optional).push_back(column.name);
    }
    std::fprintf
    (
        stream,
        "Usage: %s -input states.csv -output results.csv\n"
        "       %s -help\n"
        "\n"
        "Evaluate the compliant-sphere rheology (Jenkins & Berzi) for every row of\n"
        "a CSV table of states, with the same columns as `compliant-spheres evaluate`.\n"
        "\n"
        "Input columns (header row, any order; SI units):\n"
        "  required: %s\n"
        "  optional (may be absent or empty): %s\n"
        "    div_u default 0 (simple shear); kn needed when compliance is on;\n"
        "    beta0 default 0; phic default from mu (friction on) or 0.634;\n"
        "    effects default all; %s\n"
        "    preset       %s (the first is the default; it sets the closures\n"
        "                 below and their constants, each overridden if given)\n"
        "    radial       %s\n"
        "    restitution  %s\n"
        "    correlation  %s\n"
        "    critical     %s\n"
        "    network      %s\n"
        "    onset        %s\n"
        "Output: the input columns as given, then\n"
        "  %s\n"
        "printed with %%.17g; nan where the point is inadmissible (rigid spheres\n"
        "at phi >= phic).\n"
        "\n"
        "A bad row stops the run with its row number (1-based data row) and the\n"
        "reason; the exit status is then 2 and no output file is written.\n",
        programName, programName, joined(required).c_str(), joined(optional).c_str(),
        Effects::admissibleSpelling(), closureNames(presets).c_str(),
        closureNames(radialDistributions).c_str(),
        closureNames(effectiveRestitutions).c_str(),
        closureNames(correlationLengths).c_str(),
        closureNames(criticalVolumeFractions).c_str(),
        closureNames(networkStressRatios).c_str(),
        closureNames(networkOnsets).c_str(), outputHeader().c_str()
    );
}


std::string rowPrefix(long row)
{
    return "row " + std::to_string(row) + ": ";
}


//- A number cell; text that is not a number throws TableError naming it
double number(const std::string& value, const char* column, long row)
{
    char* end = nullptr;
    const double parsed = std::strtod(value.c_str(), &end);
    if (end == value.c_str() || *end != '\0')
    {
        throw TableError(rowPrefix(row) + column + " = '" + value + "' is not a number");
    }
    return parsed;
}


//- The model of one row: rows that share it share the Model (its
//  constructor validates and precomputes)
struct ModelKey
{
    Material material;
    std::string words[nWords];

    bool operator==(const ModelKey& other) const
    {
        for (const Column& column : columns)
        {
            if (!column.field) continue;
            const double a = material.*column.field, b = other.material.*column.field;
            if (!(a == b || (std::isnan(a) && std::isnan(b)))) return false;
        }
        for (int w = 0; w < nWords; ++w)
        {
            if (words[w] != other.words[w]) return false;
        }
        return true;
    }
};


std::string formatted(double value)
{
    if (std::isnan(value)) return "nan";
    char text[40];
    std::snprintf(text, sizeof(text), "%.17g", value);
    return text;
}


//- An admissible state must give finite numbers: an overflow is an error
//  naming the row and the state as written (the Python reader's message)
void requireFinite(const Result& result, const std::string cells[], long row)
{
    if (result.regime == Regime::inadmissible) return;
    for (const Output& output : outputs)
    {
        if (output.value && !std::isfinite(result.*output.value))
        {
            throw TableError
            (
                rowPrefix(row) + output.name + " = " + formatted(result.*output.value)
              + " at shear_rate = " + cells[1] + ", div_u = "
              + (cells[2].empty() ? "0" : cells[2])
              + ": the state is beyond what the model can represent in double"
                " precision; admissible: states whose stresses stay finite"
                " (|shear_rate|, |div_u| far below 1e150/sigma 1/s)"
            );
        }
    }
}


//- The header's positions of the contract's columns (-1: absent), and its
//  number of fields
std::vector<int> readHeader(const std::string& line, std::size_t& nFields)
{
    std::vector<std::string> fields, unknown, missing;
    if (!CsvReader::split(line, fields)) throw TableError("header: unterminated quote");
    nFields = fields.size();
    std::vector<int> position(nColumns, -1);
    for (std::size_t i = 0; i < fields.size(); ++i)
    {
        const std::string name = trimmed(fields[i]);
        int found = -1;
        for (int c = 0; c < nColumns; ++c)
        {
            if (name == columns[c].name) found = c;
        }
        if (found < 0)
        {
            unknown.push_back("'" + name + "'");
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
    std::vector<std::string> known;
    for (const Column& column : columns)
    {
        known.push_back(column.name);
        if (column.required && position[known.size() - 1] < 0) missing.push_back(column.name);
    }
    if (!unknown.empty())
    {
        throw TableError("header: unknown column(s) " + joined(unknown) + "; known: " + joined(known));
    }
    if (!missing.empty()) throw TableError("header: missing column(s) " + joined(missing));
    return position;
}


//- Evaluate every row of the input; returns the output text
std::string evaluateTable(std::istream& input, long& nRows)
{
    CsvReader reader(input);
    std::string line;
    if (!reader.next(line)) throw TableError("the input is empty (a header row is needed)");
    std::size_t nFields = 0;
    const std::vector<int> position = readHeader(line, nFields);
    std::vector<std::string> fields;

    std::string output = line + "," + outputHeader() + "\n";
    ModelKey previous;
    std::unique_ptr<Model> model;
    nRows = 0;
    while (reader.next(line))
    {
        const long row = ++nRows;
        if (!CsvReader::split(line, fields)) throw TableError(rowPrefix(row) + "unterminated quote");
        if (fields.size() != nFields)
        {
            throw TableError
            (
                rowPrefix(row) + "has " + std::to_string(fields.size())
              + " fields, the header has " + std::to_string(nFields)
            );
        }

        // The cells of the contract's columns, trimmed ("" where absent)
        std::string cells[nColumns];
        std::vector<std::string> missing;
        for (int c = 0; c < nColumns; ++c)
        {
            if (position[c] >= 0) cells[c] = trimmed(fields[position[c]]);
            if (columns[c].required && cells[c].empty()) missing.push_back(columns[c].name);
        }
        if (!missing.empty())
        {
            throw TableError(rowPrefix(row) + "missing value for " + joined(missing));
        }

        double state[3] = {0, 0, 0};                         // div_u: 0 when empty
        ModelKey key;
        for (int c = 0; c < nColumns; ++c)
        {
            if (c >= firstWord)
            {
                key.words[c - firstWord] = cells[c];
            }
            else if (!cells[c].empty())
            {
                const double value = number(cells[c], columns[c].name, row);
                (columns[c].field ? key.material.*columns[c].field : state[c]) = value;
            }
        }

        try
        {
            if (!model || !(key == previous))
            {
                model.reset();                              // a bad key leaves none
                model.reset
                (
                    new Model
                    (
                        key.material, Effects::parse(key.words[0]),
                        Closures::select
                        (
                            key.words[1], key.words[2], key.words[3],
                            key.words[4], key.words[5], key.words[6],
                            key.words[7]
                        )
                    )
                );
                previous = key;
            }
            const Result result = model->evaluate(state[0], state[1], state[2]);
            requireFinite(result, cells, row);

            output += line;
            for (const Output& column : outputs)
            {
                output += ',';
                output += column.value ? formatted(result.*column.value) : regimeName(result.regime);
            }
            output += '\n';
        }
        catch (const InputError& error)
        {
            // Named by the row, and by its column where the core's name differs
            std::string where = "row " + std::to_string(row);
            for (const Column& column : columns)
            {
                if (column.parameter && error.parameter() == column.parameter)
                {
                    where += std::string(" (column ") + column.name + ")";
                }
            }
            throw TableError(where + ": " + error.what());
        }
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
            "cannot create a temporary file beside " + path + ": " + std::strerror(errno)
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


int usageError(const std::string& message)
{
    std::fprintf(stderr, "%s: error: %s\n\n", programName, message.c_str());
    printUsage(stderr);
    return 2;
}

} // End anonymous namespace


int main(int argc, char* argv[])
{
    std::string inputPath, outputPath;
    for (int i = 1; i < argc; ++i)
    {
        const std::string argument = argv[i];
        if (argument == "-help" || argument == "--help" || argument == "-h")
        {
            printUsage(stdout);
            return 0;
        }
        std::string* path =
            argument == "-input" || argument == "--input" ? &inputPath
          : argument == "-output" || argument == "--output" ? &outputPath
          : nullptr;
        if (!path || i + 1 == argc)
        {
            return usageError("unexpected argument '" + argument + "'");
        }
        *path = argv[++i];
    }
    if (inputPath.empty() || outputPath.empty())
    {
        return usageError("-input and -output are both required");
    }

    try
    {
        std::ifstream input(inputPath.c_str(), std::ios::binary);
        if (!input) throw TableError(std::string("cannot read: ") + std::strerror(errno));
        long nRows = 0;
        writeAtomically(outputPath, evaluateTable(input, nRows));
        std::fprintf
        (
            stderr, "%s: evaluated %ld states into %s\n", programName, nRows, outputPath.c_str()
        );
    }
    catch (const TableError& error)
    {
        std::fprintf(stderr, "%s: error: %s: %s\n", programName, inputPath.c_str(), error.what());
        return 2;
    }
    catch (const std::exception& error)
    {
        std::fprintf(stderr, "%s: error: %s\n", programName, error.what());
        return 2;
    }
    return 0;
}
