// The whole sinew grammar as PEGTL 3.2 rules. PRIVATE to grammar/: only grammar/*.cpp include
// this header. docs/language.md has the same grammar in EBNF; keep the two in step.
//
// The file is parsed one *unit* at a time (a statement with its terminator, or a block header
// ending in `{`, or a `}`); the driver in parse.cpp assembles blocks and recovers from a syntax
// error by skipping to the next line. No rule uses must<>: a failed unit is reported at the
// furthest position any named rule reached, with the names of what was expected there.
#pragma once
#include <tao/pegtl.hpp>

namespace sinew::grammar::rules {
namespace pegtl = tao::pegtl;
using namespace pegtl;  // NOLINT: rule files read best with the PEGTL vocabulary unqualified

// ---- lexical -------------------------------------------------------------------------------
struct comment : seq<one<'%'>, until<at<eolf>>> {};
struct blank_char : one<' ', '\t', '\r'> {};
struct pad : star<sor<blank_char, comment>> {};

struct ident_first : ranges<'a', 'z', 'A', 'Z', '_'> {};
struct ident_char : ranges<'a', 'z', 'A', 'Z', '0', '9', '_'> {};
struct ident : seq<ident_first, star<ident_char>> {};

template <class Word>
struct kw : seq<Word, not_at<ident_char>> {};
struct kw_let : kw<TAO_PEGTL_STRING("let")> {};
struct kw_param : kw<TAO_PEGTL_STRING("param")> {};
struct kw_for : kw<TAO_PEGTL_STRING("for")> {};
struct kw_in : kw<TAO_PEGTL_STRING("in")> {};
struct kw_if : kw<TAO_PEGTL_STRING("if")> {};
struct kw_else : kw<TAO_PEGTL_STRING("else")> {};
struct kw_variant : kw<TAO_PEGTL_STRING("variant")> {};
struct kw_submodel : kw<TAO_PEGTL_STRING("submodel")> {};
struct kw_case : kw<TAO_PEGTL_STRING("case")> {};
struct kw_true : kw<TAO_PEGTL_STRING("true")> {};
struct kw_false : kw<TAO_PEGTL_STRING("false")> {};

// Numbers: `40`, `-40.00`, `.5`, `1e+009`. The sign belongs to the literal so that legacy
// argument lists (`JOINT -40.00 -40.00 ...`) need no operators.
struct digits : plus<digit> {};
struct exponent : seq<one<'e', 'E'>, opt<one<'+', '-'>>, digits> {};
struct mantissa : sor<seq<digits, opt<one<'.'>, digits>>, seq<one<'.'>, digits>> {};
struct number : seq<opt<one<'+', '-'>>, mantissa, opt<exponent>> {};

// Units: a fixed list, longest spelling first; a unit is a whole word.
struct unit_name
    : sor<TAO_PEGTL_STRING("N/mm^2"), TAO_PEGTL_STRING("N/mm\xC2\xB2"), TAO_PEGTL_STRING("N/mm2"),
          TAO_PEGTL_STRING("N/mm"), TAO_PEGTL_STRING("kN"), TAO_PEGTL_STRING("N"),
          TAO_PEGTL_STRING("mm"), TAO_PEGTL_STRING("cm"), TAO_PEGTL_STRING("m"),
          TAO_PEGTL_STRING("GPa"), TAO_PEGTL_STRING("MPa"), TAO_PEGTL_STRING("kPa"),
          TAO_PEGTL_STRING("Pa"), TAO_PEGTL_STRING("deg"), TAO_PEGTL_STRING("rad")> {};
struct unit : seq<unit_name, not_at<ident_char>> {};
struct unit_suffix : seq<star<blank_char>, unit> {};
/// A number with an optional unit; `12abc` is not a number.
struct num_lit : seq<number, sor<unit_suffix, not_at<ident_char>>> {};

struct string_char : sor<seq<one<'\\'>, any>, not_one<'"', '\n', '\\'>> {};
struct string_lit : seq<one<'"'>, star<string_char>, one<'"'>> {};
struct bool_lit : sor<kw_true, kw_false> {};

// ---- expressions ---------------------------------------------------------------------------
struct expr;
struct tuple_tail : seq<pad, one<','>, pad, expr> {};
/// `(e)` or a tuple `(a, b, ...)`; 3 numbers make a vector. A unit may follow: `(0, 0, 1) mm`.
struct paren : seq<one<'('>, pad, expr, star<tuple_tail>, pad, one<')'>, opt<unit_suffix>> {};
struct call_args : opt<expr, star<tuple_tail>> {};
/// `sqrt(x)`: no space between the name and `(`.
struct call : seq<ident, one<'('>, pad, call_args, pad, one<')'>> {};
struct index_suffix : seq<one<'['>, pad, expr, pad, one<']'>> {};
struct member_suffix : seq<one<'.'>, ident> {};
/// `J1`, `J[i]`, `radial.A`, `band[i].A`.
struct name_ref : seq<ident, star<sor<index_suffix, member_suffix>>> {};
struct primary : sor<num_lit, string_lit, bool_lit, paren, call, name_ref> {};

struct op_pow : one<'^'> {};
struct op_mul : one<'*', '/'> {};
struct op_add : one<'+', '-'> {};
struct op_cmp : sor<TAO_PEGTL_STRING("=="), TAO_PEGTL_STRING("!="), TAO_PEGTL_STRING("<="),
                    TAO_PEGTL_STRING(">="), one<'<'>, one<'>'>> {};
struct op_and : TAO_PEGTL_STRING("&&") {};
struct op_or : TAO_PEGTL_STRING("||") {};
struct op_neg : sor<seq<one<'-'>, not_at<digit>, not_at<one<'.'>>>, one<'!'>> {};

struct unary;
struct power : seq<primary, opt<pad, op_pow, pad, unary>> {};
struct unary : sor<seq<op_neg, pad, unary>, power> {};
struct mul_expr : seq<unary, star<pad, op_mul, pad, unary>> {};
struct add_expr : seq<mul_expr, star<pad, op_add, pad, mul_expr>> {};
struct cmp_expr : seq<add_expr, opt<pad, op_cmp, pad, add_expr>> {};
struct and_expr : seq<cmp_expr, star<pad, op_and, pad, cmp_expr>> {};
struct or_expr : seq<and_expr, star<pad, op_or, pad, and_expr>> {};
struct expr : or_expr {};

// ---- statements ----------------------------------------------------------------------------
/// `name=value` (no space needed) or a positional value; values in an argument list are
/// primaries, so compound expressions go in parentheses: `(2 * L)`.
struct arg_key : ident {};
struct keyword_arg : seq<arg_key, pad, one<'='>, not_at<one<'='>>, pad, primary> {};
struct flag : seq<one<'/'>, ident> {};
struct argument : sor<flag, keyword_arg, primary> {};
struct arg_list : star<plus<blank_char>, argument> {};

struct stmt_name : ident {};
struct kind_word : ident {};
/// `NAME = KIND args /FLAGS`: joints, links, nodes, surfaces, instances.
struct decl : seq<name_ref, pad, one<'='>, not_at<one<'='>>, pad, kind_word, arg_list> {};
/// `WORD args`: report, mode, force, length, activation, load, import.
struct command_word : sor<kw<TAO_PEGTL_STRING("report")>, kw<TAO_PEGTL_STRING("mode")>,
                          kw<TAO_PEGTL_STRING("force")>, kw<TAO_PEGTL_STRING("length")>,
                          kw<TAO_PEGTL_STRING("activation")>, kw<TAO_PEGTL_STRING("load")>,
                          kw<TAO_PEGTL_STRING("import")>> {};
struct command : seq<command_word, arg_list> {};
struct let_stmt : seq<kw_let, pad, stmt_name, pad, one<'='>, pad, expr> {};
struct param_stmt : seq<kw_param, pad, stmt_name, pad, one<'='>, pad, expr> {};
struct choice : ident {};
struct variant_stmt : seq<kw_variant, pad, stmt_name, pad, one<'='>, pad, choice,
                          star<pad, one<'|'>, pad, choice>> {};

struct block_open : one<'{'> {};
struct for_head : seq<kw_for, pad, stmt_name, pad, kw_in, pad, add_expr, pad,
                      TAO_PEGTL_STRING(".."), pad, add_expr, pad, block_open> {};
struct if_head : seq<kw_if, pad, expr, pad, block_open> {};
/// `} else {` or `} else if cond {` (the nested `if` closes with the same `}`).
struct else_head : seq<kw_else, pad, sor<block_open, if_head>> {};
struct block_close : seq<one<'}'>, opt<pad, else_head>> {};
/// `case w {` or, inside a loop, `case w[i] {` (indexed like `J[i]`).
struct case_head : seq<kw_case, pad, name_ref, pad, block_open> {};
struct port : ident {};
struct sub_param : seq<ident, pad, one<'='>, pad, expr> {};
struct sub_item : sor<sub_param, port> {};
struct sub_items : opt<sub_item, star<pad, one<','>, pad, sub_item>> {};
struct submodel_head : seq<kw_submodel, pad, stmt_name, pad, one<'('>, pad, sub_items, pad,
                           one<')'>, pad, block_open> {};

struct header : sor<for_head, if_head, case_head, submodel_head, block_close> {};
struct simple : sor<let_stmt, param_stmt, variant_stmt, decl, command> {};
struct terminator : sor<eol, one<';'>, eof, at<one<'}'>>> {};
/// One unit: leading blanks/comments, then a block header or a statement and its terminator.
struct unit_rule : seq<pad, sor<header, seq<opt<simple>, pad, terminator>>> {};

}  // namespace sinew::grammar::rules
