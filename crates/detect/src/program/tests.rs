extern crate std;
use super::*;
use proptest::prelude::*;
use std::vec;
use std::vec::Vec;

fn prog<'a>(code: &'a [Op], consts: &'a [f64], n_regs: usize) -> Program<'a> {
    Program::new(code, consts, n_regs, 0).unwrap()
}

#[test]
fn validation_table() {
    use ProgramError::*;
    let ret = Op::Ret { value: true };
    let cases: &[(&[Op], usize, usize, ProgramError)] = &[
        (&[], 2, 0, Empty),
        (&[ret], 1, 0, TooFewRegisters),
        (&[ret], 2, 1, TooFewRegisters),
        (&[ret], 3, usize::MAX, TooFewRegisters),
        (&[Op::Neg { dst: 0, a: 1 }], 2, 0, FallsOffEnd),
        (
            &[Op::Neg { dst: 2, a: 1 }, ret],
            2,
            0,
            BadRegister { pc: 0, reg: 2 },
        ),
        (
            &[Op::Add { dst: 0, a: 1, b: 9 }, ret],
            2,
            0,
            BadRegister { pc: 0, reg: 9 },
        ),
        (
            &[Op::Const { dst: 0, k: 1 }, ret],
            2,
            0,
            BadConst { pc: 0, k: 1 },
        ),
        (
            &[
                Op::OddRoot {
                    dst: 0,
                    a: 0,
                    k: 5,
                    odd: true,
                },
                ret,
            ],
            2,
            0,
            BadConst { pc: 0, k: 5 },
        ),
        (
            &[Op::Jump { to: 2 }, ret],
            2,
            0,
            BadJump { pc: 0, target: 2 },
        ),
        (
            &[ret, Op::Jump { to: 1 }, ret],
            2,
            0,
            BadJump { pc: 1, target: 1 },
        ),
        (
            &[
                Op::Branch {
                    a: 0,
                    cmp: Cmp::Lt,
                    b: 1,
                    then: 1,
                    other: 0,
                },
                ret,
            ],
            2,
            0,
            BadJump { pc: 0, target: 0 },
        ),
    ];
    for (code, n_regs, n_params, err) in cases {
        assert_eq!(
            Program::new(code, &[1.0], *n_regs, *n_params),
            Err(*err),
            "{code:?} n_regs={n_regs} n_params={n_params}"
        );
    }
}

#[test]
fn eval_checks_slices() {
    let code = [Op::Ret { value: false }];
    let p = Program::new(&code, &[], 3, 1).unwrap();
    assert_eq!(
        p.eval(&[], 0.0, 0.0, &mut [0.0; 3]),
        Err(ProgramError::ParamCount {
            expected: 1,
            found: 0
        })
    );
    assert_eq!(
        p.eval(&[1.0], 0.0, 0.0, &mut [0.0; 2]),
        Err(ProgramError::ScratchTooSmall {
            needed: 3,
            found: 2
        })
    );
    assert_eq!(p.eval(&[1.0], 0.0, 0.0, &mut [0.0; 8]), Ok(false));
}

/// NaN: a relation is false, its `Ne` true; `Fail` is `NoBranch`.
#[test]
fn nan_and_fail() {
    // r2 = sqrt(xo); if r2 >= yo { ret true } else { fail }
    let code = [
        Op::Sqrt { dst: 2, a: 0 },
        Op::Branch {
            a: 2,
            cmp: Cmp::Ge,
            b: 1,
            then: 2,
            other: 3,
        },
        Op::Ret { value: true },
        Op::Fail,
    ];
    let p = prog(&code, &[], 3);
    let mut s = [0.0; 3];
    assert_eq!(p.eval(&[], 4.0, 1.0, &mut s), Ok(true));
    assert_eq!(p.eval(&[], -4.0, 1.0, &mut s), Err(ProgramError::NoBranch));
    for (cmp, nan_holds) in [
        (Cmp::Lt, false),
        (Cmp::Le, false),
        (Cmp::Eq, false),
        (Cmp::Ne, true),
        (Cmp::Ge, false),
        (Cmp::Gt, false),
    ] {
        assert_eq!(cmp.holds(f64::NAN, 1.0), nan_holds, "{cmp:?}");
        assert_eq!(cmp.holds(1.0, f64::NAN), nan_holds, "{cmp:?}");
    }
}

/// Each arithmetic instruction against the `f64` operation it stands for.
#[test]
fn arithmetic_table() {
    let x = -8.0f64;
    let y = 3.0f64;
    let cases: &[(Op, f64)] = &[
        (Op::Add { dst: 2, a: 0, b: 1 }, x + y),
        (Op::Sub { dst: 2, a: 0, b: 1 }, x - y),
        (Op::Mul { dst: 2, a: 0, b: 1 }, x * y),
        (Op::Div { dst: 2, a: 0, b: 1 }, x / y),
        (Op::Neg { dst: 2, a: 0 }, 8.0),
        (Op::Powi { dst: 2, a: 0, n: 3 }, -512.0),
        (
            Op::Powi {
                dst: 2,
                a: 0,
                n: -2,
            },
            1.0 / 64.0,
        ),
        (
            Op::OddRoot {
                dst: 2,
                a: 0,
                k: 0,
                odd: true,
            },
            -2.0,
        ),
        (
            Op::OddRoot {
                dst: 2,
                a: 0,
                k: 1,
                odd: false,
            },
            4.0,
        ),
        (Op::Abs { dst: 2, a: 0 }, 8.0),
        (Op::Powf { dst: 2, a: 1, b: 1 }, 27.0),
    ];
    let consts = [1.0 / 3.0, 2.0 / 3.0];
    for (op, want) in cases {
        let code = [*op, Op::Copy { dst: 0, a: 2 }, Op::Ret { value: true }];
        let p = prog(&code, &consts, 3);
        let mut s = [0.0; 3];
        p.eval(&[], x, y, &mut s).unwrap();
        let got = s[2];
        assert!(
            (got - want).abs() <= 1e-12 * want.abs(),
            "{op:?}: {got} != {want}"
        );
    }
}

/// `(-0) + (-0)` is `-0`, the tree walk's sum `0 + (-0) + (-0)` is `+0`: `AddZ` matches.
#[test]
fn signed_zero_sums() {
    let code = [
        Op::AddZ { dst: 2, a: 0, b: 1 },
        Op::Add { dst: 3, a: 0, b: 1 },
        Op::Ret { value: true },
    ];
    let p = prog(&code, &[], 4);
    let mut s = [0.0; 4];
    p.eval(&[], -0.0, -0.0, &mut s).unwrap();
    assert!(s[2].is_sign_positive() && s[3].is_sign_negative());
}

#[cfg(feature = "std")]
#[test]
fn powi_is_std_powi() {
    for x in [0.0, -0.0, 1.5, -2.25, 1e-300, 7.0, f64::INFINITY, f64::NAN] {
        for n in [-7, -1, 0, 1, 2, 3, 8, 31, i32::MIN, i32::MAX] {
            let code = [Op::Powi { dst: 0, a: 0, n }, Op::Ret { value: true }];
            let p = prog(&code, &[], 2);
            let mut s = [0.0; 2];
            p.eval(&[], x, 0.0, &mut s).unwrap();
            let want = f64::powi(x, n);
            assert!(
                s[0].to_bits() == want.to_bits() || (s[0].is_nan() && want.is_nan()),
                "{x}^{n}"
            );
        }
    }
}

fn any_op() -> impl Strategy<Value = Op> {
    let r = 0u32..12;
    let t = 0u32..24;
    prop_oneof![
        (r.clone(), 0u32..4).prop_map(|(dst, k)| Op::Const { dst, k }),
        (r.clone(), r.clone()).prop_map(|(dst, a)| Op::Copy { dst, a }),
        (r.clone(), r.clone(), r.clone()).prop_map(|(dst, a, b)| Op::Add { dst, a, b }),
        (r.clone(), r.clone(), r.clone()).prop_map(|(dst, a, b)| Op::SubZ { dst, a, b }),
        (r.clone(), r.clone(), r.clone()).prop_map(|(dst, a, b)| Op::Div { dst, a, b }),
        (r.clone(), r.clone(), r.clone()).prop_map(|(dst, a, b)| Op::Powf { dst, a, b }),
        (r.clone(), r.clone(), any::<i32>()).prop_map(|(dst, a, n)| Op::Powi { dst, a, n }),
        (r.clone(), r.clone(), 0u32..4, any::<bool>()).prop_map(|(dst, a, k, odd)| Op::OddRoot {
            dst,
            a,
            k,
            odd
        }),
        (r.clone(), r.clone()).prop_map(|(dst, a)| Op::Log { dst, a }),
        (r.clone(), r.clone(), t.clone(), t.clone()).prop_map(|(a, b, then, other)| {
            Op::Branch {
                a,
                cmp: Cmp::Le,
                b,
                then,
                other,
            }
        }),
        t.prop_map(|to| Op::Jump { to }),
        any::<bool>().prop_map(|value| Op::Ret { value }),
        Just(Op::Fail),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, ..ProptestConfig::default() })]
    /// Random (mostly malformed) programs: `new` rejects or accepts, and an accepted one
    /// evaluates without panicking in at most `code.len()` steps (forward jumps only).
    #[test]
    fn random_programs_never_panic(
        code in proptest::collection::vec(any_op(), 0..20),
        n_regs in 0usize..12,
        n_consts in 0usize..4,
        n_params in 0usize..3,
        xo in -10.0f64..10.0,
        yo in -10.0f64..10.0,
    ) {
        let consts = [0.5, -1.0, 1.0 / 3.0, 2.0];
        if let Ok(p) = Program::new(&code, &consts[..n_consts], n_regs, n_params) {
            let mut s = [0.0; 12];
            let params = [1.0, 2.0, 3.0];
            let _ = p.eval(&params[..n_params], xo, yo, &mut s);
            let _ = p.eval(&params[..n_params], f64::NAN, yo, &mut s);
        }
    }
}

mod conservative_ops {
    use super::*;
    use crate::program::Enclosure;

    fn both(
        p: &Program,
        xo: f64,
        yo: f64,
    ) -> (Result<bool, ProgramError>, Result<bool, ProgramError>) {
        let mut s = vec![0.0; p.n_regs()];
        let mut regs = vec![Enclosure::UNWRITTEN; p.n_regs()];
        let mut reach = vec![false; p.conservative_reach_len()];
        (
            p.eval(&[], xo, yo, &mut s),
            p.eval_conservative(&[], xo, yo, &mut regs, &mut reach),
        )
    }

    /// `if xo CMP yo { ret true } else { ret false }`, negated by swapping the targets.
    fn relation(cmp: Cmp, negated: bool) -> [Op; 3] {
        let (then, other) = if negated { (2, 1) } else { (1, 2) };
        [
            Op::Branch {
                a: 0,
                cmp,
                b: 1,
                then,
                other,
            },
            Op::Ret { value: true },
            Op::Ret { value: false },
        ]
    }

    /// On exact inputs every comparison is decided, NaN included (`Ne` true, the others
    /// false), negated or not: conservative evaluation is plain evaluation there.
    #[test]
    fn points_decide_like_plain_evaluation() {
        let values = [-1.0, 0.0, -0.0, 2.5, f64::INFINITY, f64::NAN];
        for cmp in [Cmp::Lt, Cmp::Le, Cmp::Eq, Cmp::Ne, Cmp::Ge, Cmp::Gt] {
            for negated in [false, true] {
                let code = relation(cmp, negated);
                let p = prog(&code, &[], 2);
                for x in values {
                    for y in values {
                        let (plain, cons) = both(&p, x, y);
                        assert_eq!(plain, cons, "{cmp:?} negated={negated} ({x}, {y})");
                    }
                }
            }
        }
    }

    /// `sin` and `cos` of an infinite input are NaN in plain evaluation, so a comparison with
    /// them is false there; their enclosure must allow it (found by the random programs
    /// below: `inf > cos(inf)` was decided true, and conservative said safe where plain said
    /// unsafe).
    #[test]
    fn periodic_functions_of_infinity_may_be_undefined() {
        for op in [Op::Cos { dst: 2, a: 1 }, Op::Sin { dst: 2, a: 1 }] {
            for cmp in [Cmp::Gt, Cmp::Le, Cmp::Ne] {
                let code = [
                    op,
                    Op::Branch {
                        a: 0,
                        cmp,
                        b: 2,
                        then: 2,
                        other: 3,
                    },
                    Op::Ret { value: false },
                    Op::Ret { value: true },
                ];
                let p = prog(&code, &[], 3);
                for (x, y) in [(5.0, f64::INFINITY), (-5.0, f64::NEG_INFINITY)] {
                    let (plain, cons) = both(&p, x, y);
                    assert!(
                        !(plain == Ok(true) && cons == Ok(false)),
                        "{op:?} {cmp:?} ({x}, {y}): plain {plain:?}, conservative {cons:?}"
                    );
                }
            }
        }
        for y in [f64::INFINITY, f64::NEG_INFINITY] {
            assert!(Enclosure::point(y).cos().nan && Enclosure::point(y).sin().nan);
        }
        assert!(!Enclosure::new(-1e300, 1e300, false).sin().nan);
    }

    /// A `piecewise` whose condition is undecided: both branches run and the joined register
    /// holds their hull; `Fail` reachable gives `NoBranch` unless a path says unsafe.
    #[test]
    fn undecided_branches_take_both_paths() {
        // r3 = 0.1 (widened); r4 = if xo * r3 <= yo { 0 } else { 10 }; unsafe iff r4 <= 5 - ...
        let code = [
            Op::Const { dst: 3, k: 0 },
            Op::Mul { dst: 5, a: 0, b: 3 },
            Op::Branch {
                a: 5,
                cmp: Cmp::Le,
                b: 1,
                then: 3,
                other: 6,
            },
            Op::Const { dst: 6, k: 1 },
            Op::Copy { dst: 4, a: 6 },
            Op::Jump { to: 8 },
            Op::Const { dst: 7, k: 2 },
            Op::Copy { dst: 4, a: 7 },
            // unsafe iff r4 >= 5
            Op::Const { dst: 8, k: 3 },
            Op::Branch {
                a: 4,
                cmp: Cmp::Ge,
                b: 8,
                then: 10,
                other: 11,
            },
            Op::Ret { value: true },
            Op::Ret { value: false },
        ];
        let consts = [0.1, 0.0, 10.0, 5.0];
        let p = prog(&code, &consts, 9);
        // Decided: 3 * 0.1 <= 1 -> r4 = 0 -> safe; 3 * 0.1 > 0.1 -> r4 = 10 -> unsafe.
        assert_eq!(both(&p, 3.0, 1.0), (Ok(false), Ok(false)));
        assert_eq!(both(&p, 3.0, 0.1), (Ok(true), Ok(true)));
        // Undecided (3 * 0.1 rounds above 0.3): r4 in [0, 10], unsafe.
        let y = 3.0 * 0.1;
        assert_eq!(both(&p, 3.0, y), (Ok(false), Ok(true)));
        // Fail on one side of an undecided branch, safe on the other: NoBranch.
        let code = [
            Op::Const { dst: 2, k: 0 },
            Op::Mul { dst: 3, a: 0, b: 2 },
            Op::Branch {
                a: 3,
                cmp: Cmp::Le,
                b: 1,
                then: 3,
                other: 4,
            },
            Op::Ret { value: false },
            Op::Fail,
        ];
        let p = prog(&code, &[0.1], 4);
        assert_eq!(both(&p, 3.0, y).1, Err(ProgramError::NoBranch));
        assert_eq!(both(&p, 3.0, 1.0).1, Ok(false));
    }

    /// Partly undefined operands: `sqrt` of `[-u, v]` may be NaN, so `sqrt(..) >= 0` is
    /// undecided; surely undefined ones decide (`>=` false, `!=` true).
    #[test]
    fn undefined_values() {
        for (cmp, want) in [(Cmp::Ge, Ok(false)), (Cmp::Ne, Ok(true))] {
            // sqrt(xo - 0.1 * 10) CMP 0
            let code = [
                Op::Const { dst: 2, k: 0 },
                Op::Const { dst: 3, k: 1 },
                Op::Mul { dst: 4, a: 2, b: 3 },
                Op::Sub { dst: 5, a: 0, b: 4 },
                Op::Sqrt { dst: 6, a: 5 },
                Op::Const { dst: 7, k: 2 },
                Op::Branch {
                    a: 6,
                    cmp,
                    b: 7,
                    then: 7 + 1,
                    other: 9,
                },
                Op::Ret { value: true },
                Op::Ret { value: true },
                Op::Ret { value: false },
            ];
            // (jump targets: the Branch is at 6, then = 8 -> Ret true, other = 9 -> Ret false)
            let p = prog(&code, &[0.1, 10.0, 0.0], 8);
            assert_eq!(both(&p, -5.0, 0.0).1, want, "{cmp:?}: surely undefined");
            assert_eq!(both(&p, 1.0, 0.0).1, Ok(true), "{cmp:?}: maybe undefined");
            assert_eq!(both(&p, 5.0, 0.0).1, Ok(cmp == Cmp::Ge || cmp == Cmp::Ne));
        }
    }

    pub(super) fn value_op() -> impl Strategy<Value = Op> {
        let r = 0u32..12;
        let un = |f: fn(u32, u32) -> Op| (0u32..12, 0u32..12).prop_map(move |(d, a)| f(d, a));
        prop_oneof![
            any_op(),
            (r.clone(), r.clone(), r.clone()).prop_map(|(dst, a, b)| Op::Mul { dst, a, b }),
            (r.clone(), r.clone(), r.clone()).prop_map(|(dst, a, b)| Op::Sub { dst, a, b }),
            (r.clone(), r.clone(), -4i32..5).prop_map(|(dst, a, n)| Op::Powi { dst, a, n }),
            un(|dst, a| Op::Sqrt { dst, a }),
            un(|dst, a| Op::Sin { dst, a }),
            un(|dst, a| Op::Cos { dst, a }),
            un(|dst, a| Op::Tan { dst, a }),
            un(|dst, a| Op::Asin { dst, a }),
            un(|dst, a| Op::Acos { dst, a }),
            un(|dst, a| Op::Atan { dst, a }),
            un(|dst, a| Op::Exp { dst, a }),
            un(|dst, a| Op::Abs { dst, a }),
            un(|dst, a| Op::Neg { dst, a }),
            (r.clone(), r.clone(), 0u32..24, 0u32..24).prop_map(|(a, b, then, other)| {
                Op::Branch {
                    a,
                    cmp: Cmp::Gt,
                    b,
                    then,
                    other,
                }
            }),
            (r.clone(), r, 0u32..24, 0u32..24).prop_map(|(a, b, then, other)| {
                Op::Branch {
                    a,
                    cmp: Cmp::Ne,
                    b,
                    then,
                    other,
                }
            }),
        ]
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 4000, ..ProptestConfig::default() })]
        /// Random programs: every plain `f64` value lies in its enclosure, so conservative
        /// evaluation is never "safe" where plain evaluation is "unsafe", and never panics.
        #[test]
        fn never_safe_where_plain_is_unsafe(
            code in proptest::collection::vec(value_op(), 1..24),
            xo in prop_oneof![-10.0f64..10.0, Just(0.0), Just(1.0), Just(f64::NAN)],
            yo in prop_oneof![-1e3f64..1e3, Just(-1.0), Just(f64::INFINITY)],
        ) {
            let consts = [0.5, -1.0, 1.0 / 3.0, 2.0];
            // Every register written first: the guarantee is for programs whose paths write
            // each register before reading it (every program `corners::compile` emits); a
            // read of an unwritten one sees the caller's stale scratch, which plain and ball
            // evaluation read differently.
            let prelude = (2..12).map(|dst| Op::Copy { dst, a: dst % 2 });
            let code = with_targets(prelude.chain(code).collect());
            if let Ok(p) = Program::new(&code, &consts, 12, 0) {
                let (plain, cons) = both(&p, xo, yo);
                prop_assert!(!(plain == Ok(true) && cons == Ok(false)), "{:?} {:?}", plain, cons);
                if plain == Err(ProgramError::NoBranch) {
                    prop_assert_ne!(cons, Ok(false));
                }
            }
        }
    }
}

mod batch {
    use super::conservative_ops::value_op;
    use super::*;
    use crate::program::{Lanes, LANES};

    proptest! {
        #![proptest_config(ProptestConfig { cases: 3000, ..ProptestConfig::default() })]
        /// Random programs on up to 3 batches of random points (NaN, signed zeros): the batch
        /// verdicts are the scalar ones, and a failing point is the first scalar failure.
        #[test]
        fn batch_is_scalar(
            code in proptest::collection::vec(value_op(), 1..24),
            pts in proptest::collection::vec(
                (prop_oneof![-10.0f64..10.0, Just(-0.0), Just(f64::NAN)], -10.0f64..10.0),
                0..(3 * LANES + 5),
            ),
        ) {
            let consts = [0.5, -1.0, 1.0 / 3.0, 2.0];
            // Every register written first (a read of a register no instruction on the path
            // wrote sees stale scratch contents, which differ between evaluators).
            let prelude = (3..12).map(|dst| Op::Copy { dst, a: dst % 3 });
            let code = with_targets(prelude.chain(code).collect());
            if let Ok(p) = Program::new(&code, &consts, 12, 1) {
                let (xo, yo): (Vec<f64>, Vec<f64>) = pts.iter().copied().unzip();
                let mut out = vec![false; xo.len()];
                let mut regs: Vec<Lanes> = vec![[0.0; LANES]; 12];
                let mut reach = vec![0u64; p.batch_reach_len()];
                let got = p.eval_batch(&[0.25], &xo, &yo, &mut out, &mut regs, &mut reach);
                let mut s = [0.0; 12];
                let scalar: Vec<_> = pts.iter().map(|&(x, y)| p.eval(&[0.25], x, y, &mut s)).collect();
                match scalar.iter().position(|v| v.is_err()) {
                    Some(i) => prop_assert_eq!(got, Err(BatchError { index: i, error: ProgramError::NoBranch })),
                    None => {
                        prop_assert_eq!(got, Ok(()));
                        let want: Vec<bool> = scalar.into_iter().map(Result::unwrap).collect();
                        prop_assert_eq!(out, want);
                    }
                }
            }
        }
    }

    #[test]
    fn batch_checks_its_arguments() {
        let code = [Op::Ret { value: true }];
        let p = Program::new(&code, &[], 3, 1).unwrap();
        let mut regs = vec![[0.0; LANES]; 3];
        let mut reach = vec![0u64; p.batch_reach_len()];
        let mut out = [false; 2];
        let err = |error| Err(BatchError { index: 0, error });
        assert_eq!(
            p.eval_batch(&[], &[0.0; 2], &[0.0; 2], &mut out, &mut regs, &mut reach),
            err(ProgramError::ParamCount {
                expected: 1,
                found: 0
            })
        );
        assert_eq!(
            p.eval_batch(
                &[1.0],
                &[0.0; 2],
                &[0.0; 3],
                &mut out,
                &mut regs,
                &mut reach
            ),
            err(ProgramError::LengthMismatch {
                xo: 2,
                yo: 3,
                out: 2
            })
        );
        assert_eq!(
            p.eval_batch(
                &[1.0],
                &[0.0; 2],
                &[0.0; 2],
                &mut out,
                &mut regs[..2],
                &mut reach
            ),
            err(ProgramError::ScratchTooSmall {
                needed: 3,
                found: 2
            })
        );
        assert_eq!(
            p.eval_batch(&[1.0], &[0.0; 2], &[0.0; 2], &mut out, &mut regs, &mut []),
            err(ProgramError::ScratchTooSmall {
                needed: 6,
                found: 0
            })
        );
        assert_eq!(
            p.eval_batch(
                &[1.0],
                &[0.0; 2],
                &[0.0; 2],
                &mut out,
                &mut regs,
                &mut reach
            ),
            Ok(())
        );
        assert_eq!(out, [true, true]);
    }
}

/// `Program::eval_batch_par` (the `rayon` feature) against `Program::eval_batch`.
#[cfg(feature = "rayon")]
mod par {
    use super::conservative_ops::value_op;
    use super::*;
    use crate::program::{Lanes, LANES, PAR_CHUNK};

    proptest! {
        #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]
        /// Random programs on several chunks and a partial one: the verdicts and the first
        /// failure of the serial batch path, which `batch_is_scalar` checks against `eval`.
        #[test]
        fn par_is_serial(
            code in proptest::collection::vec(value_op(), 1..24),
            n in 0usize..(3 * PAR_CHUNK + 70),
            seed in any::<u64>(),
        ) {
            let consts = [0.5, -1.0, 1.0 / 3.0, 2.0];
            let prelude = (3..12).map(|dst| Op::Copy { dst, a: dst % 3 });
            let code = with_targets(prelude.chain(code).collect());
            if let Ok(p) = Program::new(&code, &consts, 12, 1) {
                let mut s = seed | 1;
                let mut next = move || {
                    s ^= s << 13;
                    s ^= s >> 7;
                    s ^= s << 17;
                    (s >> 11) as f64 / (1u64 << 53) as f64 * 20.0 - 10.0
                };
                let xo: Vec<f64> = (0..n).map(|_| next()).collect();
                let yo: Vec<f64> = (0..n).map(|_| next()).collect();
                let (mut want, mut got) = (vec![false; n], vec![false; n]);
                let mut regs: Vec<Lanes> = vec![[0.0; LANES]; 12];
                let mut reach = vec![0u64; p.batch_reach_len()];
                let serial = p.eval_batch(&[0.25], &xo, &yo, &mut want, &mut regs, &mut reach);
                let par = p.eval_batch_par(&[0.25], &xo, &yo, &mut got);
                prop_assert_eq!(par, serial);
                if serial.is_ok() {
                    prop_assert_eq!(got, want);
                }
            }
        }
    }

    /// Failures in two chunks: the error names the first failing obstacle, and every verdict
    /// before its batch is written; the arguments are checked as by `eval_batch`.
    #[test]
    fn par_reports_the_first_failure() {
        // unsafe(xo, yo) = xo <= yo, undefined where xo >= consts[0]
        let code = [
            Op::Const { dst: 2, k: 0 },
            Op::Branch {
                a: 0,
                cmp: Cmp::Ge,
                b: 2,
                then: 4,
                other: 2,
            },
            Op::Branch {
                a: 0,
                cmp: Cmp::Le,
                b: 1,
                then: 3,
                other: 5,
            },
            Op::Ret { value: true },
            Op::Fail,
            Op::Ret { value: false },
        ];
        let bound = [2.0 * PAR_CHUNK as f64 + 100.5];
        let p = Program::new(&code, &bound, 3, 0).unwrap();
        let n = 4 * PAR_CHUNK;
        // xo = i: the third chunk fails from its 101st obstacle on, the fourth throughout.
        let xo: Vec<f64> = (0..n).map(|i| i as f64).collect();
        let yo = vec![1000.0; n];
        let mut out = vec![false; n];
        assert_eq!(
            p.eval_batch_par(&[], &xo, &yo, &mut out),
            Err(BatchError {
                index: 2 * PAR_CHUNK + 101,
                error: ProgramError::NoBranch
            })
        );
        let batch_start = (2 * PAR_CHUNK + 101) / LANES * LANES;
        for (i, v) in out[..batch_start].iter().enumerate() {
            assert_eq!(*v, xo[i] <= 1000.0, "obstacle {i}");
        }
        assert_eq!(
            p.eval_batch_par(&[1.0], &xo, &yo, &mut out),
            Err(BatchError {
                index: 0,
                error: ProgramError::ParamCount {
                    expected: 0,
                    found: 1
                }
            })
        );
        assert_eq!(
            p.eval_batch_par(&[], &xo, &yo[1..], &mut out),
            Err(BatchError {
                index: 0,
                error: ProgramError::LengthMismatch {
                    xo: n,
                    yo: n - 1,
                    out: n
                }
            })
        );
    }
}

/// `code` with its jump targets made forward and in range, and a final `Ret`: random
/// programs that validate (with registers below 12).
fn with_targets(mut code: Vec<Op>) -> Vec<Op> {
    let n = code.len() as u32;
    for (pc, op) in (0u32..).zip(&mut code) {
        // A target in pc + 1 ..= n (the final Ret).
        let forward = |t: u32| pc + 1 + t % (n - pc);
        match *op {
            Op::Branch {
                ref mut then,
                ref mut other,
                ..
            } => (*then, *other) = (forward(*then), forward(*other)),
            Op::Jump { ref mut to } => *to = forward(*to),
            _ => {}
        }
    }
    code.push(Op::Ret { value: false });
    code
}
