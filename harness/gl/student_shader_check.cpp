#include "student_shader_check.hpp"

#include "glsl_lexer.hpp"

#include <map>
#include <optional>

namespace grader {

namespace {

using Tokens = std::vector<GlslToken>;

// Qualifiers that declare the program's interface, which is the harness's: refused wherever they
// are, and (in, out, inout, which also qualify a function's parameters) at global scope.
std::set<std::string> const interface_anywhere = {"uniform", "buffer", "layout", "varying", "attribute", "shared"};
std::set<std::string> const interface_at_global_scope = {"in", "out", "inout"};

// GLSL's built-in functions (4.50): a function of the same name in the student's file would
// overload it for the harness's code pasted after it (Mesa accepts `float length(vec3)`).
std::set<std::string> const builtin_functions = {
    "radians", "degrees", "sin", "cos", "tan", "asin", "acos", "atan", "sinh", "cosh", "tanh", "asinh", "acosh",
    "atanh", "pow", "exp", "log", "exp2", "log2", "sqrt", "inversesqrt", "abs", "sign", "floor", "trunc", "round",
    "roundEven", "ceil", "fract", "mod", "modf", "min", "max", "clamp", "mix", "step", "smoothstep", "isnan", "isinf",
    "floatBitsToInt", "floatBitsToUint", "intBitsToFloat", "uintBitsToFloat", "fma", "frexp", "ldexp",
    "packUnorm2x16", "packSnorm2x16", "packUnorm4x8", "packSnorm4x8", "unpackUnorm2x16", "unpackSnorm2x16",
    "unpackUnorm4x8", "unpackSnorm4x8", "packHalf2x16", "unpackHalf2x16", "packDouble2x32", "unpackDouble2x32",
    "length", "distance", "dot", "cross", "normalize", "faceforward", "reflect", "refract", "matrixCompMult",
    "outerProduct", "transpose", "determinant", "inverse", "lessThan", "lessThanEqual", "greaterThan",
    "greaterThanEqual", "equal", "notEqual", "any", "all", "not", "uaddCarry", "usubBorrow", "umulExtended",
    "imulExtended", "bitfieldExtract", "bitfieldInsert", "bitfieldReverse", "bitCount", "findLSB", "findMSB",
    "textureSize", "textureQueryLod", "textureQueryLevels", "textureSamples", "texture", "textureProj", "textureLod",
    "textureOffset", "texelFetch", "texelFetchOffset", "textureProjOffset", "textureLodOffset", "textureProjLod",
    "textureProjLodOffset", "textureGrad", "textureGradOffset", "textureProjGrad", "textureProjGradOffset",
    "textureGather", "textureGatherOffset", "textureGatherOffsets", "texture1D", "texture2D", "texture3D",
    "textureCube", "shadow2D", "dFdx", "dFdy", "dFdxFine", "dFdyFine", "dFdxCoarse", "dFdyCoarse", "fwidth",
    "fwidthFine", "fwidthCoarse", "interpolateAtCentroid", "interpolateAtSample", "interpolateAtOffset", "noise1",
    "noise2", "noise3", "noise4", "ftransform", "EmitVertex", "EndPrimitive", "barrier", "memoryBarrier"};

// The directives that would change the harness's code, and why each is refused.
std::map<std::string, std::string> const refused_directives = {
    {"undef", "#undef: your file may not undefine a macro (the harness's included)"},
    {"line", "#line is the harness's: it would renumber the lines (and files) of the code after it"},
    {"version", "#version is the harness's: its shaders begin with it; your file holds functions only"},
    {"extension", "#extension would change the language the harness's code is compiled in"},
    {"pragma", "#pragma would change how the harness's code is compiled"},
    {"include", "#include: your file is pasted whole into the harness's shaders and includes nothing"},
};

// The built-in outputs a function could write instead of the harness's (where a driver allows
// them beside its output at all).
std::set<std::string> const builtin_outputs = {"gl_FragColor", "gl_FragData"};

std::string const interface_is_the_harness = "the harness declares the shaders' uniforms, inputs and outputs; your "
                                             "file holds functions (and constants)";

bool opens(const GlslToken& t) { return t.text == "(" || t.text == "{" || t.text == "["; }
bool closes(const GlslToken& t) { return t.text == ")" || t.text == "}" || t.text == "]"; }

std::size_t constexpr most_refusals = 20;  // a file full of them: the first ones say enough

class Checker {
public:
    Checker(const std::string& file, const std::set<std::string>& harness_names)
        : file_(file), harness_names_(harness_names)
    {
    }

    std::vector<ShaderMessage> check(const std::string& text)
    {
        GlslTokens const lexed = lex_glsl(text);
        for (GlslProblem const& p : lexed.problems)
            refuse(p.line, p.column, p.message);
        Tokens const& tokens = lexed.tokens;
        for (std::size_t k = 0; k < tokens.size();) {
            if (tokens[k].text != "#") {
                code(tokens, k);
                ++k;
                continue;
            }
            if (!tokens[k].first_on_line) {
                refuse(tokens[k], "`#` may only begin a directive, at the start of a line (no `##` either)");
                ++k;
                continue;
            }
            std::size_t end = k + 1;
            while (end < tokens.size() && tokens[end].line == tokens[k].line)
                ++end;
            for (GlslComment const& c : lexed.comments)
                if (c.first_line == tokens[k].line && c.last_line > c.first_line)
                    refuse(tokens[k], "a comment that starts on a directive's line must end on it");
            directive(Tokens(tokens.begin() + long(k), tokens.begin() + long(end)));
            k = end;
        }
        at_the_end();
        if (refusals_.size() > most_refusals)
            refusals_.resize(most_refusals);
        return refusals_;
    }

private:
    struct Conditional {
        GlslToken at;               // its #if, #ifdef or #ifndef
        std::size_t brackets = 0;   // open when it began: each branch leaves as many
        bool seen_else = false;
    };

    void refuse(int line, int column, const std::string& message)
    {
        refusals_.push_back({file_, line, column, "error", message});
    }
    void refuse(const GlslToken& at, const std::string& message) { refuse(at.line, at.column, message); }

    // A token of the file's code (not of a directive).
    void code(const Tokens& tokens, std::size_t k)
    {
        GlslToken const& t = tokens[k];
        std::optional<GlslToken> const before = last_code_;
        last_code_ = t;
        // a macro's arguments are an expression: a brace or a `;` there could end the function
        // around them and declare anything after it
        if (macro_arguments_ && (t.text == "{" || t.text == "}" || t.text == ";"))
            refuse(t, "`" + t.text + "` in a macro's arguments: they hold an expression");
        if (opens(t)) {
            open_.push_back(t);
            return;
        }
        if (closes(t)) {
            if (open_.empty())
                refuse(t, "this `" + t.text + "` closes nothing your file opened: it would close the harness's code");
            else
                open_.pop_back();
            if (macro_arguments_ && open_.size() == *macro_arguments_)
                macro_arguments_.reset();
            return;
        }
        if (t.kind != GlslToken::Kind::identifier)
            return;
        bool const followed_by_parenthesis = k + 1 < tokens.size() && tokens[k + 1].text == "(";
        if (interface_anywhere.count(t.text))
            refuse(t, "`" + t.text + "`: " + interface_is_the_harness);
        else if (builtin_outputs.count(t.text))
            refuse(t, "`" + t.text + "`: the harness writes the fragment's colour; your functions return theirs");
        else if (interface_at_global_scope.count(t.text) && open_.empty())
            refuse(t, "a global `" + t.text + "` declaration: " + interface_is_the_harness);
        else if (interface_at_global_scope.count(t.text) && macro_arguments_)
            refuse(t, "`" + t.text + "` in a macro's arguments: the macro could place it at global scope");
        // at global scope, a name after a type (or a macro standing for one) and before `(` is a
        // function's declaration
        bool const declared = open_.empty() && followed_by_parenthesis && before &&
                              before->kind == GlslToken::Kind::identifier;
        if (declared && builtin_functions.count(t.text))
            refuse(t, "`" + t.text + "` is a built-in function of GLSL: a function of yours of that name would "
                      "change the harness's code that calls it; name yours otherwise");
        if (t.text == "main" && open_.empty() && followed_by_parenthesis)
            refuse(t, "main is the harness's: your file defines the exercise's functions, not main");
        // at global scope a macro with arguments (or one that stands for such a macro) could make
        // any declaration of its arguments, a function named like a built-in included
        bool const macro_call = followed_by_parenthesis && (function_macros_.count(t.text) || object_macros_.count(t.text));
        if (macro_call && open_.empty())
            refuse(t, "the macro " + t.text + " used outside a function: a macro with arguments may be used inside "
                      "your functions only");
        if (function_macros_.count(t.text) && followed_by_parenthesis && !macro_arguments_)
            macro_arguments_ = open_.size();
    }

    // One directive's line: tokens[0] is its `#`.
    void directive(const Tokens& tokens)
    {
        if (tokens.size() == 1)
            return;  // `#` alone does nothing
        GlslToken const& name = tokens[1];
        std::string const& n = name.text;
        if (name.kind != GlslToken::Kind::identifier)
            refuse(name, "`#` must be followed by a directive's name");
        else if (n == "define")
            define(tokens);
        else if (n == "if" || n == "ifdef" || n == "ifndef")
            conditionals_.push_back({tokens[0], open_.size()});
        else if (n == "elif" || n == "else" || n == "endif")
            end_of_branch(tokens[0], n);
        else if (n == "error")
            return;  // an error of the student's own
        else if (auto const why = refused_directives.find(n); why != refused_directives.end())
            refuse(name, why->second);
        else
            refuse(name, "#" + n + " is not a directive your file may use");
    }

    void define(const Tokens& tokens)
    {
        if (tokens.size() < 3 || tokens[2].kind != GlslToken::Kind::identifier) {
            refuse(tokens[1], "#define needs a name");
            return;
        }
        GlslToken const& macro = tokens[2];
        if (harness_names_.count(macro.text))
            refuse(macro, "#define " + macro.text + ": `" + macro.text +
                              "` is a name of the harness's shaders, which a macro would change; name yours otherwise");
        std::size_t body = 3;
        bool const function_like = tokens.size() > 3 && tokens[3].text == "(" && tokens[3].line == macro.line &&
                                   tokens[3].column == macro.column + int(macro.text.size());
        (function_like ? function_macros_ : object_macros_).insert(macro.text);
        if (function_like) {
            while (body < tokens.size() && tokens[body].text != ")")
                ++body;
            ++body;
        }
        // its body lands wherever the macro is used: it must not carry what the code may not hold
        int depth = 0;
        for (std::size_t k = body; k < tokens.size() && depth >= 0; ++k) {
            GlslToken const& t = tokens[k];
            if (t.text == "#")
                refuse(t, "`#` and `##` in a macro: pasting tokens could make any name");
            else if (interface_anywhere.count(t.text) || interface_at_global_scope.count(t.text))
                refuse(t, "`" + t.text + "` in a macro: " + interface_is_the_harness);
            else if (builtin_functions.count(t.text))
                refuse(t, "`" + t.text + "` in a macro: a macro could declare a function of that built-in's name; "
                          "call it from a function of yours instead");
            depth += opens(t) ? 1 : closes(t) ? -1 : 0;
        }
        if (depth != 0)
            refuse(macro, "the macro " + macro.text + " opens or closes a bracket it does not close or open");
    }

    void end_of_branch(const GlslToken& hash, const std::string& n)
    {
        if (conditionals_.empty()) {
            refuse(hash, "#" + n + " without an #if before it in your file");
            return;
        }
        Conditional& c = conditionals_.back();
        if (open_.size() != c.brackets)
            refuse(hash, "the code between the #if of line " + std::to_string(c.at.line) + " and this #" + n +
                             " leaves a bracket open or closes one it did not open");
        if (n != "endif" && c.seen_else)
            refuse(hash, "#" + n + " after #else");
        if (n == "else")
            c.seen_else = true;
        if (n == "endif")
            conditionals_.pop_back();
    }

    void at_the_end()
    {
        for (Conditional const& c : conditionals_)
            refuse(c.at, "this #if is never closed (#endif): it would hide the harness's code after your file");
        for (GlslToken const& t : open_)
            refuse(t, "this `" + t.text + "` is never closed: the harness's code after your file would land inside it");
        if (open_.empty() && last_code_ && last_code_->text != ";" && last_code_->text != "}")
            refuse(*last_code_, "your file ends in the middle of a declaration (after `" + last_code_->text +
                                    "`): the harness's code after it would continue it");
    }

    std::string const& file_;
    std::set<std::string> const& harness_names_;
    std::vector<ShaderMessage> refusals_;
    std::vector<GlslToken> open_;  // the brackets open in the file's code
    std::vector<Conditional> conditionals_;
    std::set<std::string> function_macros_;  // the file's own macros with arguments
    std::set<std::string> object_macros_;    // and without
    std::optional<std::size_t> macro_arguments_;  // inside the arguments of one: the brackets open before them
    std::optional<GlslToken> last_code_;
};

}  // namespace

std::set<std::string> names_in(const std::string& glsl)
{
    std::set<std::string> names;
    for (GlslToken const& t : lex_glsl(glsl).tokens)
        if (t.kind == GlslToken::Kind::identifier)
            names.insert(t.text);
    return names;
}

std::vector<ShaderMessage> check_student_file(const std::string& file, const std::string& text,
                                              const std::set<std::string>& harness_names)
{
    return Checker(file, harness_names).check(text);
}

std::vector<ShaderMessage> check_student_files(const std::vector<const ShaderSource*>& stages)
{
    std::set<std::string> harness_names;
    for (ShaderSource const* stage : stages)
        for (ShaderPart const& part : stage->harness_parts)
            harness_names.merge(names_in(part.text));
    std::vector<ShaderMessage> refusals;
    std::set<std::string> checked;  // a file pasted into both stages is checked once
    for (ShaderSource const* stage : stages)
        for (ShaderPart const& part : stage->student_parts)
            if (checked.insert(part.file).second)
                for (ShaderMessage& m : check_student_file(part.file, part.text, harness_names))
                    refusals.push_back(std::move(m));
    return refusals;
}

}  // namespace grader
