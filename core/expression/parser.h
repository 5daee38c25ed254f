#pragma once
// Text to expression tree. Grammar (usual precedence, '^' right-associative):
//   expr := or ; or := and ('||' and)* ; and := cmp ('&&' cmp)* ;
//   cmp := sum (('<'|'<='|'>'|'>='|'=='|'!=') sum)? ; sum := prod (('+'|'-') prod)* ;
//   prod := unary (('*'|'/') unary)* ; unary := ('-'|'+'|'!') unary | power ;
//   power := atom ('^' unary)? ; atom := number | name | name '(' args ')' | '(' expr ')'
// Names may be hierarchical ("bridgeI.armA.k_lh"). 'pi' and 'e_' are not special here:
// the constant pi is resolved by the caller's name lookup (see resolve.h). if(c, a, b) is
// a function-like form. Nesting deeper than kMaxDepth is refused, never a stack overflow.
#include "core/expression/expr.h"
#include "core/util/result.h"

#include <QStringView>

namespace paynter::expr {

constexpr int kMaxDepth = 200;
constexpr int kMaxLength = 100000;
// Long operator chains ("a+b+c+...") nest the tree without nesting the text; the recursive
// tree walkers (printer, differentiate, substitute, evaluate) need that bounded too.
constexpr int kMaxTreeDepth = 2000;

// Errors name the column (1-based) and what was expected, e.g. "column 7: expected ')'".
Result<Expr> parse(QStringView text);

} // namespace paynter::expr
