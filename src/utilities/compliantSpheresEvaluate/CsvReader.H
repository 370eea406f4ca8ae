/*---------------------------------------------------------------------------*\
    CsvReader
        The reading half of the CSV contract of compliantSpheresEvaluate and
        `compliant-spheres evaluate` (python/compliant_spheres/table.py, the
        same rules and messages): lines of text without their line ends, a
        UTF-8 byte-order mark skipped before the header, a NUL byte an error
        (not a text file), blank lines not rows; fields split with RFC 4180
        quotes within one line.
\*---------------------------------------------------------------------------*/

#ifndef compliantSpheresEvaluate_CsvReader_H
#define compliantSpheresEvaluate_CsvReader_H

#include <istream>
#include <stdexcept>
#include <string>
#include <vector>

//- A bad input: the message is printed after the input's name, exit status 2
struct TableError
:
    public std::runtime_error
{
    explicit TableError(const std::string& message)
    :
        std::runtime_error(message)
    {}
};


class CsvReader
{
    std::istream& input_;
    long lineNumber_ = 0;

public:

    explicit CsvReader(std::istream& input)
    :
        input_(input)
    {}

    //- The next line (the header first, then the non-blank lines); false at
    //  the end.  Throws TableError on a NUL byte or a failed read.
    bool next(std::string& line)
    {
        while (std::getline(input_, line))
        {
            ++lineNumber_;
            if (line.find('\0') != std::string::npos)
            {
                throw TableError
                (
                    "line " + std::to_string(lineNumber_)
                  + " holds a NUL byte: not a text CSV file"
                );
            }
            if (lineNumber_ == 1 && line.compare(0, 3, "\xEF\xBB\xBF") == 0)
            {
                line.erase(0, 3);                       // UTF-8 byte-order mark
            }
            if (!line.empty() && line.back() == '\r') line.pop_back();
            if (lineNumber_ == 1 || !line.empty()) return true;
        }
        if (input_.bad()) throw TableError("reading the input failed");
        return false;
    }

    //- The fields of one record; false on an unterminated quote
    static bool split(const std::string& line, std::vector<std::string>& fields)
    {
        fields.assign(1, std::string());
        bool quoted = false;
        for (std::string::size_type i = 0; i < line.size(); ++i)
        {
            const char c = line[i];
            if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"')
            {
                fields.back() += '"';                   // "" inside quotes
                ++i;
            }
            else if (c == '"')
            {
                quoted = !quoted;
            }
            else if (c == ',' && !quoted)
            {
                fields.emplace_back();
            }
            else
            {
                fields.back() += c;
            }
        }
        return !quoted;
    }
};


//- Text without surrounding blanks
inline std::string trimmed(const std::string& text)
{
    const char* blanks = " \t\r\n";
    const std::string::size_type first = text.find_first_not_of(blanks);
    if (first == std::string::npos) return std::string();
    return text.substr(first, text.find_last_not_of(blanks) - first + 1);
}

#endif
