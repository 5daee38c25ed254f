#pragma once
// The compiled form of an equation system: a flat list of register instructions per
// block, evaluated without any parsing, allocation or name look-up. Algebraic loops are
// solved by Newton's method with exact Jacobians from forward-mode automatic
// differentiation over the same instructions; for linear loops one step is exact.
//
// A Tape holds its registers, so each thread runs its own copy (copying is cheap).
#include "core/equations/equation_system.h"

#include <Eigen/Dense>

#include <optional>
#include <vector>

namespace paynter::equations {

enum class OpCode : unsigned char {
    Copy,
    Const,
    Neg,
    Add,
    Sub,
    Mul,
    Div,
    Pow,
    Less,
    LessEqual,
    Greater,
    GreaterEqual,
    Equal,
    NotEqual,
    And,
    Or,
    Not,
    Select,
    Call1,
    Call2,
    Lookup,
};

struct Instruction {
    OpCode op = OpCode::Copy;
    expr::Func func = expr::Func::Sin;
    int dst = 0;
    int a = 0;
    int b = 0;
    int c = 0;
    double constant = 0.0;
};

struct CompiledBlock {
    int begin = 0; // instruction range
    int end = 0;
    bool simultaneous = false;
    bool input = false; // computes a source value only (skipped when linearising)
    std::vector<int> unknowns; // simultaneous: registers solved for
    std::vector<int> residuals; // simultaneous: registers holding the residuals after the range
    std::vector<bool> implicitResiduals; // true: residual of an implicit equation (no natural scale)
    std::vector<int> equations; // indices into EquationSystem::equations
};

struct Dual {
    double v = 0.0;
    double d = 0.0;
};

class Tape {
public:
    static Result<Tape> compile(const EquationSystem& system);

    int stateCount() const { return static_cast<int>(m_stateRegisters.size()); }
    int variableCount() const { return m_variableCount; }

    // Parameter values (SI), one per entry of the system's parameter table.
    void setParameters(const std::vector<double>& values);
    std::vector<double> initialState(const EquationSystem& system) const;

    // d(state)/dt. Returns false when an algebraic loop cannot be solved or a value is
    // not finite; failure() then says which and where.
    bool derivatives(double t, const double* state, double* derivative);
    // Evaluates every variable (for outputs); values then via value().
    bool evaluateAll(double t, const double* state);
    // Evaluates only what the given variables need (the outputs a run records: on the
    // flattened flagship a small part of the whole tape). Until setRecorded is called,
    // evaluateRecorded evaluates everything.
    void setRecorded(const std::vector<int>& variables);
    bool evaluateRecorded(double t, const double* state);
    double value(int variable) const { return m_registers[variable]; }

    // Jacobians at (t, state) of [state derivatives; chosen variables] with respect to
    // [states; inputs]: the A, B, C, D of the linearised (for linear graphs: exact) model.
    bool linearise(double t, const double* state, const std::vector<int>& inputs,
        const std::vector<int>& outputs, Eigen::MatrixXd& a, Eigen::MatrixXd& b, Eigen::MatrixXd& c,
        Eigen::MatrixXd& d);

    // Jacobians of the state derivatives at (t, state) with respect to the states (a) and to
    // chosen variables held fixed (b): signals that depend on no state (a source, a product
    // of two), whose own equations are then not differentiated. For the exact solver of
    // linear models (core/solve/exact_linear): x' = A x + B w(t) + c.
    bool derivativeJacobian(
        double t, const double* state, const std::vector<int>& held, Eigen::MatrixXd& a, Eigen::MatrixXd& b);
    // The current value of a parameter (index into the parameter table), SI.
    double parameter(int index) const { return m_registers[m_parameterBase + index]; }

    // Forward-mode directional derivatives at (t, state) along `directions` tangents of the
    // states (ds[k], one entry per state; nullptr = none) and of the parameters (dp[k], one
    // entry per entry of the parameter table; nullptr = none, which with unit ds gives the
    // columns of the state Jacobian): the right-hand side of the forward
    // sensitivity equations, derivativeTangent[k] = J ds[k] + (df/dp) dp[k]. With
    // `variables` not empty every block runs and variableTangent[k] receives those
    // variables' tangents (outputs). Unlike linearise(), inputs follow dp (a step's
    // amplitude); comparisons have derivative 0, so a parameter that moves a switching time
    // is not differentiated correctly (callers check for that). Loops: implicit function
    // theorem. Returns false when the evaluation fails (failure() says why).
    bool tangents(double t, const double* state, int directions, const double* const* ds,
        const double* const* dp, double* const* derivativeTangent, const std::vector<int>& variables = {},
        double* const* variableTangent = nullptr);
    int parameterCount() const { return m_parameterCount; }

    const QString& failure() const { return m_failure; }
    // Names of variables the derivative program reads (for sparsity: which states each
    // derivative depends on); used to find the Jacobian's bandwidth.
    std::vector<std::vector<int>> derivativeDependencies(const EquationSystem& system) const;

private:
    template <typename T>
    static void run(const Instruction* begin, const Instruction* end, T* registers,
        const std::vector<LookupTable>& tables);
    // A stretch of a block list: one simultaneous block, or consecutive explicit blocks
    // whose instructions are contiguous, run as one range. On flattened models the
    // per-block loop cost as much as the arithmetic (bench/, row 1).
    struct Segment {
        int begin = 0; // instruction range of an explicit stretch
        int end = 0;
        int block = -1; // >= 0: the simultaneous block to solve instead
        int firstCheck = 0; // the stretch's entries in m_checks
        int endCheck = 0;
    };
    struct FiniteCheck {
        int reg = 0; // the explicit block's unknown
        int block = 0; // for the message
    };
    std::vector<Segment> segmentsOf(const std::vector<int>& blocks);
    // The blocks the variables depend on (their own included), in evaluation order.
    std::vector<int> blocksFor(const std::vector<int>& variables) const;
    bool runSegments(const std::vector<Segment>& segments);
    bool solveSimultaneous(const CompiledBlock& block);
    bool checkFinite(const CompiledBlock& block);
    bool runDualBlocks(const std::vector<int>& blocks, bool withInputs);
    void runDualBlock(const CompiledBlock& block);

    std::vector<Instruction> m_code;
    std::vector<CompiledBlock> m_blocks;
    std::vector<int> m_derivativeBlocks; // blocks needed for the state derivatives
    std::vector<int> m_allBlocks;
    std::vector<Segment> m_derivativeSegments;
    std::vector<Segment> m_allSegments;
    std::optional<std::vector<Segment>> m_recordedSegments;
    std::vector<int> m_blockOf; // per variable: the block that sets it, or -1
    std::vector<std::vector<int>> m_blockReads; // per block: the other blocks it reads
    std::vector<FiniteCheck> m_checks;
    std::vector<double> m_registers;
    std::vector<Dual> m_dual;
    std::vector<int> m_stateRegisters;
    std::vector<int> m_derivativeRegisters;
    std::vector<QString> m_variableNames;
    std::vector<QString> m_blockOrigins;
    std::vector<LookupTable> m_tables;
    int m_variableCount = 0;
    int m_parameterBase = 0;
    int m_parameterCount = 0;
    int m_timeRegister = 0;
    QString m_failure;
    // Newton workspace for simultaneous blocks (kept to avoid allocation per call)
    Eigen::MatrixXd m_jacobian;
    Eigen::VectorXd m_residual;
    Eigen::PartialPivLU<Eigen::MatrixXd> m_lu;
};

} // namespace paynter::equations
