/*---------------------------------------------------------------------------*\
    Effects
        The five switches of MODEL.md "The effects".  Each adds one physical
        ingredient to the simplest kinetic theory of section 2:
          pairDistribution  the Garzo-Dufty correction J (eq. 32)
          friction          effective restitution eps(e, mu, beta0) and phic(mu)
                            (eqs. 33-34)
          correlation       correlated clusters L > sigma above 0.49 (eqs. 35-36)
          compliance        finite contact duration tauc (eq. 38)
          contactNetwork    rate-independent stresses above phic (eqs. 44-45);
                            needs compliance
        Spelled "all", "none" or names joined by '+', e.g.
        "friction+compliance" (the Python reference also accepts ',').
\*---------------------------------------------------------------------------*/

#ifndef compliantSpheres_Effects_H
#define compliantSpheres_Effects_H

#include "InputError.H"

#include <string>

namespace compliantSpheres
{

struct Effects
{
    bool pairDistribution = false;
    bool friction = false;
    bool correlation = false;
    bool compliance = false;
    bool contactNetwork = false;

    //- The admissible spellings, for error messages
    static const char* admissibleSpelling()
    {
        return
            "all, none or names joined by + from pairDistribution, friction, "
            "correlation, compliance, contactNetwork";
    }

    //- The full model
    static Effects all()
    {
        Effects effects;
        effects.pairDistribution = true;
        effects.friction = true;
        effects.correlation = true;
        effects.compliance = true;
        effects.contactNetwork = true;
        return effects;
    }

    //- The simplest kinetic theory of section 2
    static Effects none()
    {
        return Effects();
    }

    //- Read "all", "none" or names joined by '+' (or ','); surrounding
    //  blanks are ignored and an empty text means "all", as in the Python
    //  reference.  Unknown names, and separators with no name ("+"), throw
    //  InputError("effects", ...).
    //  (The consistency of the combination is checked by check().)
    static Effects parse(const std::string& spelling)
    {
        const std::string text = trimmed(spelling);
        if (text.empty() || text == "all") return all();
        if (text == "none") return none();

        Effects effects;
        bool named = false;
        std::string::size_type start = 0;
        while (start <= text.size())
        {
            std::string::size_type end = text.find_first_of("+,", start);
            if (end == std::string::npos) end = text.size();
            const std::string name = trimmed(text.substr(start, end - start));
            start = end + 1;
            if (name.empty()) continue;
            named = true;
            if (name == "pairDistribution") effects.pairDistribution = true;
            else if (name == "friction") effects.friction = true;
            else if (name == "correlation") effects.correlation = true;
            else if (name == "compliance") effects.compliance = true;
            else if (name == "contactNetwork") effects.contactNetwork = true;
            else
            {
                throw InputError
                (
                    "effects", text, admissibleSpelling(),
                    "unknown effect '" + name + "'"
                );
            }
        }
        if (!named)
        {
            // "+" or "," alone: no effect named, so neither all nor none
            throw InputError("effects", text, admissibleSpelling(), "it names no effect");
        }
        return effects;
    }

    //- The inverse of parse: "all", "none" or names joined by '+'
    std::string str() const
    {
        if (*this == all()) return "all";
        std::string text;
        const bool on[5] =
            {pairDistribution, friction, correlation, compliance, contactNetwork};
        const char* names[5] =
            {"pairDistribution", "friction", "correlation", "compliance",
             "contactNetwork"};
        for (int i = 0; i < 5; ++i)
        {
            if (!on[i]) continue;
            if (!text.empty()) text += '+';
            text += names[i];
        }
        return text.empty() ? std::string("none") : text;
    }

    //- Reject the one inconsistent combination (MODEL.md "The effects":
    //  contactNetwork needs compliance)
    void check() const
    {
        if (contactNetwork && !compliance)
        {
            throw InputError
            (
                "effects", str(), "contactNetwork only together with compliance",
                "the elastic stresses exist only for compliant spheres"
            );
        }
    }

    bool operator==(const Effects& other) const
    {
        return
            pairDistribution == other.pairDistribution
         && friction == other.friction
         && correlation == other.correlation
         && compliance == other.compliance
         && contactNetwork == other.contactNetwork;
    }

    bool operator!=(const Effects& other) const { return !(*this == other); }

private:

    static std::string trimmed(const std::string& text)
    {
        const char* blanks = " \t\r\n";
        const std::string::size_type first = text.find_first_not_of(blanks);
        if (first == std::string::npos) return std::string();
        const std::string::size_type last = text.find_last_not_of(blanks);
        return text.substr(first, last - first + 1);
    }
};

} // End namespace compliantSpheres

#endif
