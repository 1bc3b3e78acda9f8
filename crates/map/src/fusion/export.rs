//! The fused map in OctoMap's files: `.bt` through [`crate::octomap::write_bt`], and a
//! `ColorOcTree` `.ot` through [`crate::octomap::write_semantic_ot`] whose colours are
//! the winning classes' display colours, with the `<file>.labels.json` sidecar
//! ([`ColorMode::Labels`]); any OctoMap viewer shows the labels. Reading such a file
//! back gives each labelled leaf certain evidence for its class
//! ([`ClassEvidence::certain`]): the `.ot` keeps no evidence, the exact map file does.

use semcell_core::ClassTable;

use super::{ClassEvidence, FusedPayload};
use crate::octomap::ot::UNSET_COLOR;
use crate::octomap::{ColorMode, OtColors, OtRecord};

impl OtRecord for FusedPayload {
    const TREE_TYPE: &'static str = "ColorOcTree";
    const RECORD_BYTES: usize = 7;

    fn encode(&self, colors: &OtColors, out: &mut Vec<u8>) {
        out.extend_from_slice(&self.log_odds.to_le_bytes());
        let c = match colors.mode {
            ColorMode::Rgb => None,
            ColorMode::Labels => self.label().map(ClassTable::color),
        };
        out.extend_from_slice(&c.unwrap_or(UNSET_COLOR));
    }

    fn decode(record: &[u8], colors: &OtColors) -> Self {
        let log_odds = f32::from_le_bytes([record[0], record[1], record[2], record[3]]);
        let c = [record[4], record[5], record[6]];
        let evidence = match colors.mode {
            ColorMode::Labels if c != UNSET_COLOR => colors
                .label_of_color
                .get(&c)
                .map(|&l| ClassEvidence::certain(l))
                .unwrap_or_default(),
            _ => ClassEvidence::default(),
        };
        FusedPayload { log_odds, evidence }
    }

    fn label(&self) -> Option<u16> {
        FusedPayload::label(self)
    }
}
