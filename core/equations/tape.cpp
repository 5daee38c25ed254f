#include "core/equations/tape.h"

#include "core/expression/calculus.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace paynter::equations {

namespace {

    using expr::Func;
    using expr::Op;

    // ---- scalar arithmetic for double and Dual --------------------------------------
    inline double valueOf(double x)
    {
        return x;
    }
    inline double valueOf(const Dual& x)
    {
        return x.v;
    }
    inline Dual operator+(Dual a, Dual b)
    {
        return { a.v + b.v, a.d + b.d };
    }
    inline Dual operator-(Dual a, Dual b)
    {
        return { a.v - b.v, a.d - b.d };
    }
    inline Dual operator-(Dual a)
    {
        return { -a.v, -a.d };
    }
    inline Dual operator*(Dual a, Dual b)
    {
        return { a.v * b.v, a.d * b.v + a.v * b.d };
    }
    inline Dual operator/(Dual a, Dual b)
    {
        return { a.v / b.v, (a.d * b.v - a.v * b.d) / (b.v * b.v) };
    }

    inline double sgn(double x)
    {
        return x > 0 ? 1.0 : (x < 0 ? -1.0 : 0.0);
    }

    inline double apply1(Func f, double x)
    {
        return expr::applyFunction(f, x);
    }

    inline Dual apply1(Func f, Dual x)
    {
        const double v = expr::applyFunction(f, x.v);
        double slope = 0.0;
        switch (f) {
        case Func::Sin:
            slope = std::cos(x.v);
            break;
        case Func::Cos:
            slope = -std::sin(x.v);
            break;
        case Func::Tan:
            slope = 1.0 + v * v;
            break;
        case Func::Asin:
            slope = 1.0 / std::sqrt(1.0 - x.v * x.v);
            break;
        case Func::Acos:
            slope = -1.0 / std::sqrt(1.0 - x.v * x.v);
            break;
        case Func::Atan:
            slope = 1.0 / (1.0 + x.v * x.v);
            break;
        case Func::Sinh:
            slope = std::cosh(x.v);
            break;
        case Func::Cosh:
            slope = std::sinh(x.v);
            break;
        case Func::Tanh:
            slope = 1.0 - v * v;
            break;
        case Func::Exp:
            slope = v;
            break;
        case Func::Log:
            slope = 1.0 / x.v;
            break;
        case Func::Log10:
            slope = 1.0 / (x.v * std::log(10.0));
            break;
        case Func::Sqrt:
            slope = 0.5 / v;
            break;
        case Func::Abs:
            slope = sgn(x.v);
            break;
        default:
            slope = 0.0;
            break;
        }
        return { v, x.d == 0.0 ? 0.0 : slope * x.d };
    }

    inline double apply2(Func f, double a, double b)
    {
        return expr::applyFunction(f, a, b);
    }

    inline Dual power(Dual a, Dual b)
    {
        const double v = std::pow(a.v, b.v);
        double d = 0.0;
        if (a.d != 0.0)
            d += (b.v == 0.0 ? 0.0 : b.v * std::pow(a.v, b.v - 1.0)) * a.d;
        if (b.d != 0.0)
            d += v * std::log(a.v) * b.d;
        return { v, d };
    }
    inline double power(double a, double b)
    {
        return std::pow(a, b);
    }

    inline Dual apply2(Func f, Dual a, Dual b)
    {
        switch (f) {
        case Func::Atan2: {
            const double r2 = a.v * a.v + b.v * b.v;
            return { std::atan2(a.v, b.v), (b.v * a.d - a.v * b.d) / r2 };
        }
        case Func::Pow:
            return power(a, b);
        case Func::Min:
            return a.v <= b.v ? a : b;
        case Func::Max:
            return a.v >= b.v ? a : b;
        default:
            return { std::nan(""), 0.0 };
        }
    }

    inline double flag(bool b)
    {
        return b ? 1.0 : 0.0;
    }
    template <typename T> inline T fromFlag(bool b)
    {
        return T { flag(b) };
    }
    template <> inline Dual fromFlag<Dual>(bool b)
    {
        return { flag(b), 0.0 };
    }

    double lookup(const LookupTable& table, double x, double& slope)
    {
        const auto& xs = table.x;
        const auto& ys = table.y;
        if (xs.size() == 1 || x <= xs.front()) {
            slope = 0.0;
            return ys.front();
        }
        if (x >= xs.back()) {
            slope = 0.0;
            return ys.back();
        }
        const auto upper = std::upper_bound(xs.begin(), xs.end(), x);
        const std::size_t i = static_cast<std::size_t>(upper - xs.begin());
        slope = (ys[i] - ys[i - 1]) / (xs[i] - xs[i - 1]);
        return ys[i - 1] + slope * (x - xs[i - 1]);
    }

    // ---- compiler -------------------------------------------------------------------
    class Compiler {
    public:
        Compiler(const EquationSystem& system, std::vector<Instruction>& code, std::vector<double>& initial)
            : m_system(system)
            , m_code(code)
            , m_initial(initial)
        {
        }

        int variableRegister(int variable) const { return variable; }
        int parameterRegister(int parameter) const
        {
            return static_cast<int>(m_system.variables.size()) + parameter;
        }

        int newRegister(double initialValue = 0.0)
        {
            m_initial.push_back(initialValue);
            return static_cast<int>(m_initial.size()) - 1;
        }

        int constant(double value)
        {
            const auto it = m_constants.find(value);
            if (it != m_constants.end() && !std::isnan(value))
                return it->second;
            const int r = newRegister(value);
            m_constants[value] = r;
            return r;
        }

        // Compiles e; writes into dst if dst >= 0, else into a fresh register. Returns it.
        int compile(const expr::Expr& e, int dst = -1)
        {
            int leaf = -1;
            switch (e->op) {
            case Op::Number:
                leaf = constant(e->number);
                break;
            case Op::Variable:
                leaf = variableRegister(e->index);
                break;
            case Op::Parameter:
                leaf = parameterRegister(e->index);
                break;
            default:
                break;
            }
            if (leaf >= 0) {
                if (dst < 0 || dst == leaf)
                    return leaf;
                emit({ OpCode::Copy, Func::Sin, dst, leaf, 0, 0, 0.0 });
                return dst;
            }
            std::vector<int> args;
            for (const auto& a : e->args)
                args.push_back(compile(a));
            const int out = dst >= 0 ? dst : newRegister();
            Instruction in { OpCode::Copy, Func::Sin, out, args.empty() ? 0 : args[0],
                args.size() > 1 ? args[1] : 0, args.size() > 2 ? args[2] : 0, 0.0 };
            switch (e->op) {
            case Op::Neg:
                in.op = OpCode::Neg;
                break;
            case Op::Add:
                in.op = OpCode::Add;
                break;
            case Op::Sub:
                in.op = OpCode::Sub;
                break;
            case Op::Mul:
                in.op = OpCode::Mul;
                break;
            case Op::Div:
                in.op = OpCode::Div;
                break;
            case Op::Pow:
                in.op = OpCode::Pow;
                break;
            case Op::Less:
                in.op = OpCode::Less;
                break;
            case Op::LessEqual:
                in.op = OpCode::LessEqual;
                break;
            case Op::Greater:
                in.op = OpCode::Greater;
                break;
            case Op::GreaterEqual:
                in.op = OpCode::GreaterEqual;
                break;
            case Op::Equal:
                in.op = OpCode::Equal;
                break;
            case Op::NotEqual:
                in.op = OpCode::NotEqual;
                break;
            case Op::And:
                in.op = OpCode::And;
                break;
            case Op::Or:
                in.op = OpCode::Or;
                break;
            case Op::Not:
                in.op = OpCode::Not;
                break;
            case Op::If:
                in.op = OpCode::Select;
                break;
            case Op::Call:
                in.op = e->args.size() == 1 ? OpCode::Call1 : OpCode::Call2;
                in.func = e->func;
                break;
            default:
                break; // Symbol: rejected before compilation
            }
            emit(in);
            return out;
        }

        void emit(const Instruction& in) { m_code.push_back(in); }

    private:
        const EquationSystem& m_system;
        std::vector<Instruction>& m_code;
        std::vector<double>& m_initial;
        std::map<double, int> m_constants;
    };

} // namespace

template <typename T>
void Tape::run(const Instruction* begin, const Instruction* end, T* r, const std::vector<LookupTable>& tables)
{
    for (const Instruction* in = begin; in != end; ++in) {
        switch (in->op) {
        case OpCode::Copy:
            r[in->dst] = r[in->a];
            break;
        case OpCode::Const:
            r[in->dst] = T { in->constant };
            break;
        case OpCode::Neg:
            r[in->dst] = -r[in->a];
            break;
        case OpCode::Add:
            r[in->dst] = r[in->a] + r[in->b];
            break;
        case OpCode::Sub:
            r[in->dst] = r[in->a] - r[in->b];
            break;
        case OpCode::Mul:
            r[in->dst] = r[in->a] * r[in->b];
            break;
        case OpCode::Div:
            r[in->dst] = r[in->a] / r[in->b];
            break;
        case OpCode::Pow:
            r[in->dst] = power(r[in->a], r[in->b]);
            break;
        case OpCode::Less:
            r[in->dst] = fromFlag<T>(valueOf(r[in->a]) < valueOf(r[in->b]));
            break;
        case OpCode::LessEqual:
            r[in->dst] = fromFlag<T>(valueOf(r[in->a]) <= valueOf(r[in->b]));
            break;
        case OpCode::Greater:
            r[in->dst] = fromFlag<T>(valueOf(r[in->a]) > valueOf(r[in->b]));
            break;
        case OpCode::GreaterEqual:
            r[in->dst] = fromFlag<T>(valueOf(r[in->a]) >= valueOf(r[in->b]));
            break;
        case OpCode::Equal:
            r[in->dst] = fromFlag<T>(valueOf(r[in->a]) == valueOf(r[in->b]));
            break;
        case OpCode::NotEqual:
            r[in->dst] = fromFlag<T>(valueOf(r[in->a]) != valueOf(r[in->b]));
            break;
        case OpCode::And:
            r[in->dst] = fromFlag<T>(valueOf(r[in->a]) != 0.0 && valueOf(r[in->b]) != 0.0);
            break;
        case OpCode::Or:
            r[in->dst] = fromFlag<T>(valueOf(r[in->a]) != 0.0 || valueOf(r[in->b]) != 0.0);
            break;
        case OpCode::Not:
            r[in->dst] = fromFlag<T>(valueOf(r[in->a]) == 0.0);
            break;
        case OpCode::Select:
            r[in->dst] = valueOf(r[in->a]) != 0.0 ? r[in->b] : r[in->c];
            break;
        case OpCode::Call1:
            r[in->dst] = apply1(in->func, r[in->a]);
            break;
        case OpCode::Call2:
            r[in->dst] = apply2(in->func, r[in->a], r[in->b]);
            break;
        case OpCode::Lookup: {
            double slope = 0.0;
            const double v = lookup(tables[static_cast<std::size_t>(in->b)], valueOf(r[in->a]), slope);
            if constexpr (std::is_same_v<T, Dual>)
                r[in->dst] = Dual { v, slope * r[in->a].d };
            else
                r[in->dst] = v;
            break;
        }
        }
    }
}

Result<Tape> Tape::compile(const EquationSystem& system)
{
    Tape tape;
    tape.m_variableCount = static_cast<int>(system.variables.size());
    tape.m_parameterBase = tape.m_variableCount;
    tape.m_parameterCount = static_cast<int>(system.parameters.size());
    tape.m_timeRegister = system.timeVariable;
    tape.m_tables = system.tables;
    std::vector<double> initial(
        system.variables.size() + static_cast<std::size_t>(system.parameters.size()), 0.0);
    Compiler compiler(system, tape.m_code, initial);
    for (const auto& v : system.variables)
        tape.m_variableNames.push_back(v.name);

    for (const auto& eq : system.equations)
        if (!expr::symbolNames(eq.rhs).empty())
            return Result<Tape>::failure(Subject::element(eq.origin),
                QStringLiteral("unresolved name in the equation of '%1'")
                    .arg(system.variables[eq.target].name));

    for (const auto& block : system.blocks) {
        CompiledBlock compiled;
        compiled.begin = static_cast<int>(tape.m_code.size());
        compiled.simultaneous = block.simultaneous;
        compiled.equations = block.equations;
        compiled.input = true;
        QStringList origins;
        for (int index : block.equations) {
            const Equation& eq = system.equations[index];
            compiled.input = compiled.input && system.variables[eq.target].kind == VariableKind::Input;
            if (!origins.contains(eq.origin))
                origins << eq.origin;
            compiled.unknowns.push_back(eq.target);
            if (!block.simultaneous) {
                if (eq.table >= 0) {
                    const int argument = compiler.compile(eq.rhs);
                    compiler.emit({ OpCode::Lookup, Func::Sin, eq.target, argument, eq.table, 0, 0.0 });
                } else {
                    compiler.compile(eq.rhs, eq.target);
                }
                continue;
            }
            compiled.implicitResiduals.push_back(eq.implicit);
            if (eq.implicit) {
                compiled.residuals.push_back(compiler.compile(eq.rhs, compiler.newRegister()));
            } else {
                int value;
                if (eq.table >= 0) {
                    value = compiler.newRegister();
                    compiler.emit(
                        { OpCode::Lookup, Func::Sin, value, compiler.compile(eq.rhs), eq.table, 0, 0.0 });
                } else {
                    value = compiler.compile(eq.rhs, compiler.newRegister());
                }
                const int residual = compiler.newRegister();
                compiler.emit({ OpCode::Sub, Func::Sin, residual, eq.target, value, 0, 0.0 });
                compiled.residuals.push_back(residual);
            }
        }
        compiled.end = static_cast<int>(tape.m_code.size());
        tape.m_blocks.push_back(std::move(compiled));
        tape.m_blockOrigins.push_back(origins.join(QStringLiteral(", ")));
    }
    tape.m_registers = initial;
    tape.m_dual.assign(initial.size(), Dual {});

    for (const auto& s : system.states) {
        tape.m_stateRegisters.push_back(s.variable);
        tape.m_derivativeRegisters.push_back(s.derivative);
    }

    // Which blocks each block reads, to find the blocks any set of variables needs.
    tape.m_blockOf.assign(system.variables.size(), -1);
    for (int b = 0; b < static_cast<int>(tape.m_blocks.size()); ++b)
        for (int u : tape.m_blocks[b].unknowns)
            tape.m_blockOf[u] = b;
    tape.m_blockReads.resize(tape.m_blocks.size());
    for (int b = 0; b < static_cast<int>(tape.m_blocks.size()); ++b) {
        std::set<int> reads;
        for (int eqIndex : tape.m_blocks[b].equations)
            for (int v : expr::leafIndices(system.equations[eqIndex].rhs, Op::Variable))
                if (v >= 0 && tape.m_blockOf[v] >= 0 && tape.m_blockOf[v] != b)
                    reads.insert(tape.m_blockOf[v]);
        tape.m_blockReads[b].assign(reads.begin(), reads.end());
    }
    for (int b = 0; b < static_cast<int>(tape.m_blocks.size()); ++b)
        tape.m_allBlocks.push_back(b);
    tape.m_derivativeBlocks = tape.blocksFor(tape.m_derivativeRegisters);
    tape.m_derivativeSegments = tape.segmentsOf(tape.m_derivativeBlocks);
    tape.m_allSegments = tape.segmentsOf(tape.m_allBlocks);
    return tape;
}

std::vector<Tape::Segment> Tape::segmentsOf(const std::vector<int>& blocks)
{
    std::vector<Segment> segments;
    for (int b : blocks) {
        const CompiledBlock& block = m_blocks[b];
        if (block.simultaneous) {
            segments.push_back({ block.begin, block.end, b, 0, 0 });
            continue;
        }
        if (segments.empty() || segments.back().block >= 0 || segments.back().end != block.begin) {
            const int check = static_cast<int>(m_checks.size());
            segments.push_back({ block.begin, block.begin, -1, check, check });
        }
        segments.back().end = block.end;
        m_checks.push_back({ block.unknowns.front(), b });
        segments.back().endCheck = static_cast<int>(m_checks.size());
    }
    return segments;
}

void Tape::setParameters(const std::vector<double>& values)
{
    std::copy(values.begin(), values.end(), m_registers.begin() + m_parameterBase);
}

std::vector<double> Tape::initialState(const EquationSystem& system) const
{
    std::vector<double> x;
    for (const auto& s : system.states) {
        const auto v
            = expr::evaluate(s.initial, { nullptr, [&](int p) { return m_registers[m_parameterBase + p]; } });
        x.push_back(v.value_or(std::nan("")));
    }
    return x;
}

bool Tape::checkFinite(const CompiledBlock& block)
{
    for (int u : block.unknowns)
        if (!std::isfinite(m_registers[u])) {
            m_failure
                = QStringLiteral("'%1' (element '%2') became %3")
                      .arg(m_variableNames[u], m_blockOrigins[&block - m_blocks.data()],
                          std::isnan(m_registers[u]) ? QStringLiteral("NaN") : QStringLiteral("infinite"));
            return false;
        }
    return true;
}

bool Tape::solveSimultaneous(const CompiledBlock& block)
{
    const int n = static_cast<int>(block.unknowns.size());
    const Instruction* begin = m_code.data() + block.begin;
    const Instruction* end = m_code.data() + block.end;
    m_jacobian.resize(n, n);
    m_residual.resize(n);
    int perturbations = 0;
    for (int iteration = 0; iteration < 100; ++iteration) {
        run(begin, end, m_registers.data(), m_tables);
        double scale = 0.0;
        for (int i = 0; i < n; ++i) {
            m_residual[i] = m_registers[block.residuals[i]];
            scale = std::max(scale, std::abs(m_registers[block.unknowns[i]]));
        }
        if (!m_residual.allFinite())
            break;
        // Explicit equations have residual = unknown - value, in the unknown's own scale,
        // so a linear loop is recognised as solved after one step without a new Jacobian.
        if (iteration > 0) {
            bool converged = true;
            for (int i = 0; i < n && converged; ++i)
                converged = !block.implicitResiduals[i]
                    && std::abs(m_residual[i]) <= 1e-14 * (1.0 + std::abs(m_registers[block.unknowns[i]]));
            if (converged)
                return checkFinite(block);
        }
        {
            // Column j of d(residual)/d(unknowns) by one forward-mode pass.
            for (std::size_t i = 0; i < m_registers.size(); ++i)
                m_dual[i] = { m_registers[i], 0.0 };
            for (int j = 0; j < n; ++j) {
                m_dual[block.unknowns[j]].d = 1.0;
                run(begin, end, m_dual.data(), m_tables);
                for (int i = 0; i < n; ++i)
                    m_jacobian(i, j) = m_dual[block.residuals[i]].d;
                m_dual[block.unknowns[j]].d = 0.0;
            }
            m_lu.compute(m_jacobian);
            const double det = std::abs(m_lu.determinant());
            if (!std::isfinite(det) || det == 0.0) {
                // A nonlinear law can be flat exactly at the guess (f*abs(f) at f = 0):
                // nudge the guess a few times before calling the loop singular.
                if (perturbations++ < 3) {
                    for (int u : block.unknowns)
                        m_registers[u] += 1e-6 * (1.0 + std::abs(m_registers[u]));
                    continue;
                }
                m_failure
                    = QStringLiteral("the algebraic loop through %1 is singular (it has no unique solution)")
                          .arg(m_blockOrigins[&block - m_blocks.data()]);
                return false;
            }
        }
        const Eigen::VectorXd step = m_lu.solve(-m_residual);
        double stepNorm = 0.0;
        for (int i = 0; i < n; ++i) {
            m_registers[block.unknowns[i]] += step[i];
            stepNorm = std::max(stepNorm, std::abs(step[i]));
        }
        if (stepNorm <= 1e-13 * (1.0 + scale)) {
            run(begin, end, m_registers.data(), m_tables);
            return checkFinite(block);
        }
    }
    m_failure = QStringLiteral("the algebraic loop through %1 did not converge")
                    .arg(m_blockOrigins[&block - m_blocks.data()]);
    return false;
}

bool Tape::runSegments(const std::vector<Segment>& segments)
{
    for (const Segment& segment : segments) {
        if (segment.block >= 0) {
            if (!solveSimultaneous(m_blocks[segment.block]))
                return false;
            continue;
        }
        run(m_code.data() + segment.begin, m_code.data() + segment.end, m_registers.data(), m_tables);
        // The first non-finite unknown in evaluation order is the one to report.
        for (int i = segment.firstCheck; i < segment.endCheck; ++i) {
            const FiniteCheck& check = m_checks[static_cast<std::size_t>(i)];
            if (!std::isfinite(m_registers[check.reg]) && !checkFinite(m_blocks[check.block]))
                return false;
        }
    }
    return true;
}

bool Tape::derivatives(double t, const double* state, double* derivative)
{
    m_registers[m_timeRegister] = t;
    for (std::size_t i = 0; i < m_stateRegisters.size(); ++i)
        m_registers[m_stateRegisters[i]] = state[i];
    if (!runSegments(m_derivativeSegments))
        return false;
    for (std::size_t i = 0; i < m_derivativeRegisters.size(); ++i)
        derivative[i] = m_registers[m_derivativeRegisters[i]];
    return true;
}

bool Tape::evaluateAll(double t, const double* state)
{
    m_registers[m_timeRegister] = t;
    for (std::size_t i = 0; i < m_stateRegisters.size(); ++i)
        m_registers[m_stateRegisters[i]] = state[i];
    return runSegments(m_allSegments);
}

std::vector<int> Tape::blocksFor(const std::vector<int>& variables) const
{
    std::vector<bool> needed(m_blocks.size(), false);
    std::vector<int> work;
    const auto need = [&](int b) {
        if (b >= 0 && !needed[b]) {
            needed[b] = true;
            work.push_back(b);
        }
    };
    for (int v : variables)
        if (v >= 0 && v < static_cast<int>(m_blockOf.size()))
            need(m_blockOf[v]);
    while (!work.empty()) {
        const int b = work.back();
        work.pop_back();
        for (int read : m_blockReads[b])
            need(read);
    }
    std::vector<int> blocks;
    for (int b = 0; b < static_cast<int>(m_blocks.size()); ++b)
        if (needed[b])
            blocks.push_back(b);
    return blocks;
}

void Tape::setRecorded(const std::vector<int>& variables)
{
    m_recordedSegments = segmentsOf(blocksFor(variables));
}

bool Tape::evaluateRecorded(double t, const double* state)
{
    if (!m_recordedSegments)
        return evaluateAll(t, state);
    m_registers[m_timeRegister] = t;
    for (std::size_t i = 0; i < m_stateRegisters.size(); ++i)
        m_registers[m_stateRegisters[i]] = state[i];
    return runSegments(*m_recordedSegments);
}

bool Tape::runDualBlocks(const std::vector<int>& blocks, bool withInputs)
{
    for (int b : blocks) {
        const CompiledBlock& block = m_blocks[b];
        if (!block.input || withInputs)
            runDualBlock(block);
    }
    return true;
}

void Tape::runDualBlock(const CompiledBlock& block)
{
    const Instruction* begin = m_code.data() + block.begin;
    const Instruction* end = m_code.data() + block.end;
    if (!block.simultaneous) {
        run(begin, end, m_dual.data(), m_tables);
        return;
    }
    // Implicit function theorem: du = -J^-1 * (dr with du = 0).
    const int n = static_cast<int>(block.unknowns.size());
    for (int u : block.unknowns)
        m_dual[u].d = 0.0;
    run(begin, end, m_dual.data(), m_tables);
    Eigen::VectorXd rhs(n);
    for (int i = 0; i < n; ++i)
        rhs[i] = m_dual[block.residuals[i]].d;
    std::vector<Dual> scratch(m_dual.size());
    for (std::size_t i = 0; i < m_dual.size(); ++i)
        scratch[i] = { m_dual[i].v, 0.0 };
    Eigen::MatrixXd jac(n, n);
    for (int j = 0; j < n; ++j) {
        scratch[block.unknowns[j]].d = 1.0;
        run(begin, end, scratch.data(), m_tables);
        for (int i = 0; i < n; ++i)
            jac(i, j) = scratch[block.residuals[i]].d;
        scratch[block.unknowns[j]].d = 0.0;
    }
    const Eigen::VectorXd du = jac.fullPivLu().solve(-rhs);
    for (int i = 0; i < n; ++i)
        m_dual[block.unknowns[i]].d = du[i];
}

bool Tape::derivativeJacobian(
    double t, const double* state, const std::vector<int>& held, Eigen::MatrixXd& a, Eigen::MatrixXd& b)
{
    const int n = stateCount();
    const int m = static_cast<int>(held.size());
    std::vector<double> scratch(static_cast<std::size_t>(n));
    if (!derivatives(t, state, scratch.data()))
        return false;
    a.resize(n, n);
    b.resize(n, m);
    for (int seed = 0; seed < n + m; ++seed) {
        for (std::size_t i = 0; i < m_registers.size(); ++i)
            m_dual[i] = { m_registers[i], 0.0 };
        if (seed < n)
            m_dual[m_stateRegisters[seed]].d = 1.0;
        // A held variable's own block would overwrite its seed with its true derivative, so
        // the seeds are imposed again before every block.
        for (int block : m_derivativeBlocks) {
            for (int j = 0; j < m; ++j)
                m_dual[held[j]].d = seed == n + j ? 1.0 : 0.0;
            runDualBlock(m_blocks[block]);
        }
        for (int j = 0; j < m; ++j) // a derivative may be a held signal itself
            m_dual[held[j]].d = seed == n + j ? 1.0 : 0.0;
        for (int i = 0; i < n; ++i)
            (seed < n ? a(i, seed) : b(i, seed - n)) = m_dual[m_derivativeRegisters[i]].d;
    }
    return true;
}

bool Tape::linearise(double t, const double* state, const std::vector<int>& inputs,
    const std::vector<int>& outputs, Eigen::MatrixXd& a, Eigen::MatrixXd& b, Eigen::MatrixXd& c,
    Eigen::MatrixXd& d)
{
    if (!evaluateAll(t, state))
        return false;
    const int n = stateCount();
    const int m = static_cast<int>(inputs.size());
    const int p = static_cast<int>(outputs.size());
    a.resize(n, n);
    b.resize(n, m);
    c.resize(p, n);
    d.resize(p, m);
    for (int seed = 0; seed < n + m; ++seed) {
        for (std::size_t i = 0; i < m_registers.size(); ++i)
            m_dual[i] = { m_registers[i], 0.0 };
        const int seedRegister = seed < n ? m_stateRegisters[seed] : inputs[seed - n];
        m_dual[seedRegister].d = 1.0;
        runDualBlocks(m_allBlocks, false);
        for (int i = 0; i < n; ++i)
            (seed < n ? a(i, seed) : b(i, seed - n)) = m_dual[m_derivativeRegisters[i]].d;
        for (int i = 0; i < p; ++i)
            (seed < n ? c(i, seed) : d(i, seed - n)) = m_dual[outputs[i]].d;
    }
    return true;
}

bool Tape::tangents(double t, const double* state, int directions, const double* const* ds,
    const double* const* dp, double* const* derivativeTangent, const std::vector<int>& variables,
    double* const* variableTangent)
{
    const bool all = !variables.empty();
    m_registers[m_timeRegister] = t;
    for (std::size_t i = 0; i < m_stateRegisters.size(); ++i)
        m_registers[m_stateRegisters[i]] = state[i];
    if (!runSegments(all ? m_allSegments : m_derivativeSegments))
        return false;
    // Every register a pass reads is either a seed (state, parameter) or written by the
    // pass before it is read, so the values are copied once for all directions.
    for (std::size_t i = 0; i < m_registers.size(); ++i)
        m_dual[i] = { m_registers[i], 0.0 };
    const int n = stateCount();
    for (int k = 0; k < directions; ++k) {
        for (int i = 0; i < n; ++i)
            m_dual[m_stateRegisters[i]].d = ds ? ds[k][i] : 0.0;
        for (int i = 0; i < m_parameterCount; ++i)
            m_dual[m_parameterBase + i].d = dp ? dp[k][i] : 0.0;
        runDualBlocks(all ? m_allBlocks : m_derivativeBlocks, true);
        for (int i = 0; i < n; ++i)
            derivativeTangent[k][i] = m_dual[m_derivativeRegisters[i]].d;
        for (std::size_t i = 0; i < variables.size(); ++i)
            variableTangent[k][i] = m_dual[variables[i]].d;
    }
    return true;
}

std::vector<std::vector<int>> Tape::derivativeDependencies(const EquationSystem& system) const
{
    // For every variable, the set of states it depends on, propagated in block order.
    std::vector<std::vector<int>> dependsOn(system.variables.size());
    for (int i = 0; i < stateCount(); ++i)
        dependsOn[m_stateRegisters[i]] = { i };
    for (const auto& block : m_blocks) {
        std::set<int> merged;
        for (int eqIndex : block.equations)
            for (int v : expr::leafIndices(system.equations[eqIndex].rhs, Op::Variable))
                if (v >= 0)
                    merged.insert(dependsOn[v].begin(), dependsOn[v].end());
        for (int u : block.unknowns)
            dependsOn[u].assign(merged.begin(), merged.end());
    }
    std::vector<std::vector<int>> result;
    for (int d : m_derivativeRegisters)
        result.push_back(dependsOn[d]);
    return result;
}

} // namespace paynter::equations
