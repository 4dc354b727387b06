use super::*;
use crate::engine::norms::MACHEPS;
use crate::model::Membership;

const NOVARS: Vars<'static> = Vars {
    inputs: &[],
    outputs: &[],
};

fn mf(shape: Membership) -> Mf {
    Mf::new(&shape, 1.0, None)
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-12
}

#[test]
fn piecewise_linear_shapes() {
    let t = mf(Membership::Triangle {
        a: 0.0,
        b: 1.0,
        c: 3.0,
    });
    assert_eq!(t.eval(-1.0, MACHEPS, NOVARS), 0.0);
    assert!(close(t.eval(0.5, MACHEPS, NOVARS), 0.5));
    assert_eq!(t.eval(1.0, MACHEPS, NOVARS), 1.0);
    assert!(close(t.eval(2.0, MACHEPS, NOVARS), 0.5));
    assert_eq!(t.eval(3.5, MACHEPS, NOVARS), 0.0);

    let z = mf(Membership::Trapezoid {
        a: 0.0,
        b: 1.0,
        c: 2.0,
        d: 4.0,
    });
    assert!(close(z.eval(0.25, MACHEPS, NOVARS), 0.25));
    assert_eq!(z.eval(1.5, MACHEPS, NOVARS), 1.0);
    assert!(close(z.eval(3.0, MACHEPS, NOVARS), 0.5));

    let r = mf(Membership::Rectangle {
        start: 1.0,
        end: 2.0,
    });
    assert_eq!(r.eval(0.9, MACHEPS, NOVARS), 0.0);
    assert_eq!(r.eval(1.5, MACHEPS, NOVARS), 1.0);

    let up = mf(Membership::Ramp {
        start: 0.0,
        end: 2.0,
    });
    let down = mf(Membership::Ramp {
        start: 2.0,
        end: 0.0,
    });
    assert!(close(up.eval(0.5, MACHEPS, NOVARS), 0.25));
    assert!(close(down.eval(0.5, MACHEPS, NOVARS), 0.75));
    assert_eq!(up.eval(3.0, MACHEPS, NOVARS), 1.0);

    let d = mf(Membership::Discrete(vec![
        (0.0, 0.2),
        (1.0, 1.0),
        (3.0, 0.0),
    ]));
    assert!(close(d.eval(-5.0, MACHEPS, NOVARS), 0.2));
    assert!(close(d.eval(0.5, MACHEPS, NOVARS), 0.6));
    assert!(close(d.eval(2.0, MACHEPS, NOVARS), 0.5));
    assert!(close(d.eval(9.0, MACHEPS, NOVARS), 0.0));

    let b = mf(Membership::Binary {
        start: 1.0,
        direction: 5.0,
    });
    assert_eq!(b.eval(0.5, MACHEPS, NOVARS), 0.0);
    assert_eq!(b.eval(1.5, MACHEPS, NOVARS), 1.0);
}

#[test]
fn curved_shapes() {
    let g = mf(Membership::Gaussian {
        mean: 1.0,
        sigma: 2.0,
    });
    assert!(close(g.eval(3.0, MACHEPS, NOVARS), (-0.5f64).exp()));
    let b = mf(Membership::Bell {
        center: 0.0,
        width: 2.0,
        slope: 1.0,
    });
    assert!(close(b.eval(2.0, MACHEPS, NOVARS), 0.5));
    let c = mf(Membership::Cosine {
        center: 0.0,
        width: 2.0,
    });
    assert!(close(c.eval(0.5, MACHEPS, NOVARS), 0.5));
    assert_eq!(c.eval(1.5, MACHEPS, NOVARS), 0.0);
    let s = mf(Membership::Sigmoid {
        inflection: 1.0,
        slope: 3.0,
    });
    assert!(close(s.eval(1.0, MACHEPS, NOVARS), 0.5));
    let ss = mf(Membership::SShape {
        start: 0.0,
        end: 2.0,
    });
    assert!(close(ss.eval(0.5, MACHEPS, NOVARS), 0.125));
    assert!(close(ss.eval(1.5, MACHEPS, NOVARS), 0.875));
    let zs = mf(Membership::ZShape {
        start: 0.0,
        end: 2.0,
    });
    assert!(close(zs.eval(0.5, MACHEPS, NOVARS), 0.875));
    let pi = mf(Membership::PiShape {
        a: 0.0,
        b: 2.0,
        c: 4.0,
        d: 6.0,
    });
    assert!(close(pi.eval(3.0, MACHEPS, NOVARS), 1.0));
    assert!(close(pi.eval(0.5, MACHEPS, NOVARS), 0.125));
    let cc = mf(Membership::Concave {
        inflection: 0.0,
        end: 1.0,
    });
    // (1 - 0) / (2 - 0 - 0.5)
    assert!(close(cc.eval(0.5, MACHEPS, NOVARS), 1.0 / 1.5));
    let sp = mf(Membership::Spike {
        center: 0.0,
        width: 10.0,
    });
    assert!(close(sp.eval(1.0, MACHEPS, NOVARS), (-1.0f64).exp()));
    let gp = mf(Membership::GaussianProduct {
        mean_a: 0.0,
        sigma_a: 1.0,
        mean_b: 2.0,
        sigma_b: 1.0,
    });
    assert_eq!(gp.eval(1.0, MACHEPS, NOVARS), 1.0);
    assert!(close(gp.eval(3.0, MACHEPS, NOVARS), (-0.5f64).exp()));
    let sd = mf(Membership::SigmoidDifference {
        left: 0.0,
        rising: 10.0,
        falling: 10.0,
        right: 2.0,
    });
    assert!(sd.eval(1.0, MACHEPS, NOVARS) > 0.99);
    let spr = mf(Membership::SigmoidProduct {
        left: 0.0,
        rising: 10.0,
        falling: -10.0,
        right: 2.0,
    });
    assert!(spr.eval(1.0, MACHEPS, NOVARS) > 0.99);
}

#[test]
fn height_scales() {
    let t = Mf::new(
        &Membership::Triangle {
            a: 0.0,
            b: 1.0,
            c: 2.0,
        },
        0.5,
        None,
    );
    assert!(close(t.eval(0.5, MACHEPS, NOVARS), 0.25));
    assert_eq!(t.knots().unwrap()[1], (1.0, 0.5));
}

#[test]
fn sugeno_terms() {
    let l = mf(Membership::Linear(vec![2.0, 3.0, 1.0]));
    let v = Vars {
        inputs: &[1.0, 2.0],
        outputs: &[],
    };
    assert_eq!(l.eval(0.3, MACHEPS, v), 9.0);
    assert_eq!(mf(Membership::Constant(0.7)).eval(123.0, MACHEPS, v), 0.7);
}

#[test]
fn tsukamoto_inverts_monotonic_terms() {
    let r = mf(Membership::Ramp {
        start: 0.0,
        end: 10.0,
    });
    assert!(close(r.tsukamoto(0.3, 0.0, 10.0, NOVARS), 3.0));
    let s = mf(Membership::Sigmoid {
        inflection: 5.0,
        slope: 2.0,
    });
    let z = s.tsukamoto(0.3, 0.0, 10.0, NOVARS);
    assert!(close(s.eval(z, 0.0, NOVARS), 0.3));
    // fuzzylite's S/Z inverses pick the closer of two candidate roots;
    // hand-computed: S(0,4) at 0.2 → √(0.5·0.2·16); Z(0,4) at 0.2 → √(0.5·0.8·16).
    let ss = mf(Membership::SShape {
        start: 0.0,
        end: 4.0,
    });
    assert!(close(ss.tsukamoto(0.2, 0.0, 4.0, NOVARS), 1.6f64.sqrt()));
    let zs = mf(Membership::ZShape {
        start: 0.0,
        end: 4.0,
    });
    assert!(close(zs.tsukamoto(0.2, 0.0, 4.0, NOVARS), 6.4f64.sqrt()));
    let cc = mf(Membership::Concave {
        inflection: 0.0,
        end: 1.0,
    });
    // (i − e)/μ(w) + 2e − i with μ(0.5) = 1/1.5.
    assert!(close(cc.tsukamoto(0.5, 0.0, 1.0, NOVARS), -1.5 + 2.0));
}

#[test]
fn knots_restrict_with_limits() {
    let k = vec![(1.0, 0.0), (1.0, 1.0), (3.0, 1.0), (3.0, 0.0)];
    let r = restrict(&k, 0.0, 2.0);
    assert_eq!(r, vec![(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (2.0, 1.0)]);
    let r = restrict(&k, 1.0, 3.0);
    assert_eq!(r, vec![(1.0, 1.0), (3.0, 1.0)]);
    let t = mf(Membership::Triangle {
        a: 0.0,
        b: 1.0,
        c: 2.0,
    });
    let r = restrict(&t.knots().unwrap(), -1.0, 1.5);
    assert_eq!(r, vec![(-1.0, 0.0), (0.0, 0.0), (1.0, 1.0), (1.5, 0.5)]);
}

/// `(∫μ, ∫xμ)` by composite Simpson on 200,000 panels (fourth order: far
/// below 1e-12 on these smooth pieces).
fn simpson(m: &Mf, a: f64, b: f64) -> (f64, f64) {
    let vars = Vars {
        inputs: &[],
        outputs: &[],
    };
    let n = 200_000;
    let h = (b - a) / n as f64;
    let (mut s0, mut s1) = (0.0, 0.0);
    for k in 0..=n {
        let x = a + k as f64 * h;
        let w = if k == 0 || k == n {
            1.0
        } else if k % 2 == 1 {
            4.0
        } else {
            2.0
        };
        let y = m.eval(x, 0.0, vars);
        s0 += w * y;
        s1 += w * x * y;
    }
    (s0 * h / 3.0, s1 * h / 3.0)
}

#[test]
fn closed_form_areas_match_numerical_integration() {
    let shapes = [
        Membership::Gaussian {
            mean: 3.0,
            sigma: 0.2,
        },
        Membership::GaussianProduct {
            mean_a: 3.5,
            sigma_a: 0.1,
            mean_b: 3.3,
            sigma_b: 0.3,
        },
        Membership::GaussianProduct {
            mean_a: 1.0,
            sigma_a: 0.4,
            mean_b: 2.0,
            sigma_b: 0.7,
        },
        Membership::Spike {
            center: 3.64,
            width: 1.04,
        },
        Membership::Concave {
            inflection: 5.65,
            end: 6.25,
        },
        Membership::Concave {
            inflection: 0.85,
            end: 0.25,
        },
        Membership::Cosine {
            center: 3.25,
            width: 0.65,
        },
        Membership::PiShape {
            a: 4.0,
            b: 4.5,
            c: 4.5,
            d: 5.0,
        },
        Membership::SShape {
            start: 5.5,
            end: 6.5,
        },
        Membership::ZShape {
            start: 0.0,
            end: 1.0,
        },
        Membership::Triangle {
            a: 0.5,
            b: 1.0,
            c: 1.5,
        },
    ];
    for shape in shapes {
        let m = Mf::new(&shape, 0.8, None);
        // Pieces between consecutive kinks (and the range ends), each
        // also cut at an arbitrary inner point.
        let mut pts = vec![0.0, 6.5];
        m.kinks(&mut pts);
        if let Membership::GaussianProduct {
            mean_a: ma,
            sigma_a: sa,
            mean_b: mb,
            sigma_b: sb,
        } = m.shape
        {
            let (pa, pb) = (1.0 / (sa * sa), 1.0 / (sb * sb));
            pts.push((ma * pa + mb * pb) / (pa + pb));
        }
        pts.retain(|x| (0.0..=6.5).contains(x));
        pts.sort_by(f64::total_cmp);
        pts.dedup();
        for w in pts.windows(2) {
            let cut = w[0] + 0.37 * (w[1] - w[0]);
            for (a, b) in [(w[0], w[1]), (w[0], cut), (cut, w[1])] {
                let got = m.area_moment(a, b).expect("closed form");
                let want = simpson(&m, a, b);
                assert!(
                    (got.0 - want.0).abs() <= 1e-12 && (got.1 - want.1).abs() <= 1e-11,
                    "{:?} on [{a}, {b}]: {got:?} vs {want:?}",
                    m.shape
                );
            }
        }
    }
    // A far Gaussian tail keeps its relative accuracy (erfc, not erf).
    let g = Mf::new(
        &Membership::Gaussian {
            mean: 0.0,
            sigma: 1.0,
        },
        1.0,
        None,
    );
    let (area, _) = g.area_moment(8.0, 9.0).unwrap();
    let want = simpson(&g, 8.0, 9.0).0;
    assert!(((area - want) / want).abs() < 1e-9, "{area} vs {want}");
}
