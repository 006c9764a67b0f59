//! Filling and factoring the condensed global system on one mesh (COLNEW's block linear
//! algebra part): the bordered band form of [`crate::banded`] by default, or faer's sparse LU
//! ([`crate::sparse`]).
//!
//! Unknowns are the mesh states along the domain (interfaces carry two) and then the border:
//! the parameters and copies of end values that a non-separated condition needs far from where
//! it is placed. Rows: the conditions, the copies' link rows, then `m*` continuity rows per
//! subinterval `[-Gamma | I | Pi]`.

use crate::discrete::Discrete;
use crate::error::BvpError;
use crate::sparse::SparseSystem;

impl Discrete<'_> {
    /// Fill and factor the bordered band form (the default).
    pub(crate) fn assemble_banded(&mut self) -> Result<(), BvpError> {
        let lay = self.lay;
        let (mstar, np) = (lay.mstar, lay.np);
        let nc = self.g.len();
        let ny = self.y.len();
        let nz = self.z.len();
        let ycol: Vec<usize> = (0..ny).map(|c| self.y_column(c)).collect();
        // Place each condition at its rightmost state; entries more than one state to the left
        // of it become border copies tied to their state by a link row.
        self.links.clear();
        let mut cond_rows: Vec<(usize, usize)> = Vec::with_capacity(nc); // (start column, max position)
        for i in 0..nc {
            let mut lo = usize::MAX;
            let mut hi = 0usize;
            for c in 0..ny {
                if self.dgdy[i * ny + c] != 0.0 {
                    let pos = ycol[c] / mstar;
                    lo = lo.min(pos);
                    hi = hi.max(pos);
                }
            }
            if lo == usize::MAX {
                cond_rows.push((0, 0));
                continue;
            }
            let keep_from = hi.saturating_sub(1).max(lo);
            for c in 0..ny {
                if self.dgdy[i * ny + c] != 0.0 {
                    let col = ycol[c];
                    if col / mstar < keep_from && !self.links.contains(&col) {
                        self.links.push(col);
                    }
                }
            }
            cond_rows.push((keep_from * mstar, hi));
        }
        let nb = np + self.links.len();
        let band = &mut self.band;
        band.reset(nz, nb, 3 * mstar);
        for (i, &(st, _)) in cond_rows.iter().enumerate() {
            let row = band.push_row(st);
            for c in 0..ny {
                let v = self.dgdy[i * ny + c];
                if v == 0.0 {
                    continue;
                }
                let col = ycol[c];
                if col >= st {
                    band.add_band(row, col, v);
                } else {
                    let l = self.links.iter().position(|&x| x == col).unwrap_or(0);
                    band.add_border(row, np + l, v);
                }
            }
            for q in 0..np {
                band.add_border(row, q, self.dgdp[i * np + q]);
            }
        }
        for (l, &col) in self.links.iter().enumerate() {
            let row = band.push_row(col);
            band.add_band(row, col, 1.0);
            band.add_border(row, np + l, -1.0);
        }
        for (q, b) in self.blocks[..self.intervals.len()].iter().enumerate() {
            let st = self.intervals[q].state;
            for r in 0..mstar {
                let row = band.push_row(st);
                for c in 0..mstar {
                    band.add_band(row, st + c, -b.gamma[r * mstar + c]);
                }
                band.add_band(row, st + mstar + r, 1.0);
                for c in 0..np {
                    band.add_border(row, c, b.pi[r * np + c]);
                }
            }
        }
        band.factor().map_err(|e| BvpError::SingularSystem {
            kind: crate::error::Singularity::ZeroPivot { index: e.column },
            intervals: 0,
        })
    }

    /// Fill and factor through faer's sparse LU.
    pub(crate) fn assemble_sparse(&mut self) -> Result<(), BvpError> {
        let lay = self.lay;
        let (mstar, np) = (lay.mstar, lay.np);
        let nc = self.g.len();
        let ny = self.y.len();
        let nz = self.z.len();
        let mut pattern = Vec::new();
        for i in 0..nc {
            for c in 0..ny {
                if self.dgdy[i * ny + c] != 0.0 {
                    pattern.push((i, self.y_column(c)));
                }
            }
            for q in 0..np {
                if self.dgdp[i * np + q] != 0.0 {
                    pattern.push((i, nz + q));
                }
            }
        }
        if self.sparse.is_none() || pattern != self.cond_pattern {
            let mut entries = pattern.clone();
            for (q, iv) in self.intervals.iter().enumerate() {
                let row0 = nc + q * mstar;
                for r in 0..mstar {
                    for c in 0..mstar {
                        entries.push((row0 + r, iv.state + c));
                    }
                    entries.push((row0 + r, iv.state + mstar + r));
                    for c in 0..np {
                        entries.push((row0 + r, nz + c));
                    }
                }
            }
            self.sparse = Some(SparseSystem::new(self.unknowns(), entries));
            self.cond_pattern = pattern;
        }
        let Some(global) = self.sparse.as_mut() else {
            return Err(BvpError::SingularSystem {
                kind: crate::error::Singularity::ZeroPivot { index: 0 },
                intervals: 0,
            });
        };
        let vals = &mut global.values;
        let mut e = 0;
        for i in 0..nc {
            for c in 0..ny {
                let v = self.dgdy[i * ny + c];
                if v != 0.0 {
                    vals[e] = v;
                    e += 1;
                }
            }
            for q in 0..np {
                let v = self.dgdp[i * np + q];
                if v != 0.0 {
                    vals[e] = v;
                    e += 1;
                }
            }
        }
        for b in &self.blocks[..self.intervals.len()] {
            for r in 0..mstar {
                for c in 0..mstar {
                    vals[e] = -b.gamma[r * mstar + c];
                    e += 1;
                }
                vals[e] = 1.0;
                e += 1;
                for c in 0..np {
                    vals[e] = b.pi[r * np + c];
                    e += 1;
                }
            }
        }
        global.factor()
    }
}
