//! SII (the device's EEPROM): an image builder, a loader for raw dumps, the category
//! walk the ESC needs, and the authored youBot images.
//!
//! Layout (ETG.1000.6, ETG.2010; docs/ethercat.md §"SII (EEPROM)"): words 0..0x3F are the header (word 4 alias,
//! 7 checksum, 8..15 vendor/product/revision/serial, 0x18..0x1C standard mailbox,
//! 0x3E size in kbit − 1, 0x3F version); categories start at word 0x40, each a type
//! word, a length word (in words), then the data; type 0xFFFF ends the list.

use std::path::Path;

use thiserror::Error;

/// Word offset of the first category.
pub const FIRST_CATEGORY_WORD: usize = 0x40;
/// Category type: Strings.
pub const CAT_STRINGS: u16 = 10;
/// Category type: General.
pub const CAT_GENERAL: u16 = 30;
/// Category type: FMMU.
pub const CAT_FMMU: u16 = 40;
/// Category type: SyncManager.
pub const CAT_SYNC_MANAGER: u16 = 41;
/// Category type: TxPDO (inputs, device → master).
pub const CAT_TXPDO: u16 = 50;
/// Category type: RxPDO (outputs, master → device).
pub const CAT_RXPDO: u16 = 51;
/// Category type: End.
pub const CAT_END: u16 = 0xFFFF;

/// Why an SII image could not be built or loaded.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum SiiError {
    /// The dump file could not be read.
    #[error("cannot read SII dump `{path}`: {source}")]
    Io {
        /// The path.
        path: String,
        /// The cause.
        source: std::io::Error,
    },
    /// The dump is shorter than the 64-word header or has an odd length.
    #[error(
        "SII dump of {len} bytes: need an even length of at least 128 bytes (the 64-word header)"
    )]
    BadLength {
        /// Bytes in the dump.
        len: usize,
    },
    /// A string longer than the 255 bytes a Strings entry can hold.
    #[error("SII string {index} is {len} bytes long; a Strings entry holds at most 255")]
    StringTooLong {
        /// Index of the string (1-based, as the General category refers to it).
        index: usize,
        /// Its length.
        len: usize,
    },
    /// More strings than the Strings category can count.
    #[error("{count} SII strings; the Strings category counts at most 255")]
    TooManyStrings {
        /// Number of strings.
        count: usize,
    },
    /// A category longer than its 16-bit word count.
    #[error("SII category {kind} is {words} words long; the length word holds at most 65535")]
    CategoryTooLong {
        /// Category type.
        kind: u16,
        /// Its length in words.
        words: usize,
    },
}

/// Identity words 8..15.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Identity {
    /// Vendor ID.
    pub vendor: u32,
    /// Product code.
    pub product: u32,
    /// Revision number.
    pub revision: u32,
    /// Serial number.
    pub serial: u32,
}

/// The standard mailbox of words 0x18..0x1C.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct MailboxConfig {
    /// Receive mailbox (SM0, master → device) offset.
    pub receive_offset: u16,
    /// Receive mailbox size (0 = none).
    pub receive_size: u16,
    /// Send mailbox (SM1, device → master) offset.
    pub send_offset: u16,
    /// Send mailbox size (0 = none).
    pub send_size: u16,
    /// Supported mailbox protocols (bit 2 = CoE; keep 0 for the raw TMCL mailbox).
    pub protocols: u16,
}

impl MailboxConfig {
    /// Whether a mailbox exists as ethercrab decides it (docs/ethercat.md §"Mailbox and CoE").
    #[must_use]
    pub fn present(&self) -> bool {
        self.receive_size > 0 || self.send_size > 0
    }
}

/// One SyncManager entry of the SII SyncManager category.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SiiSyncManager {
    /// Physical start address.
    pub start: u16,
    /// Length in bytes (0 for process data whose size comes from the PDOs).
    pub len: u16,
    /// Control byte.
    pub control: u8,
    /// Enable byte.
    pub enable: u8,
    /// Type: 1 mailbox out, 2 mailbox in, 3 outputs, 4 inputs.
    pub kind: u8,
}

/// One PDO entry: its object and its bit length.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PdoEntry {
    /// Object index.
    pub index: u16,
    /// Subindex.
    pub subindex: u8,
    /// CoE data type code (0x0004 INTEGER32, 0x0005 UNSIGNED8, 0x0007 UNSIGNED32, …).
    pub data_type: u8,
    /// Length in bits.
    pub bits: u8,
}

/// A PDO of the TxPDO or RxPDO category.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Pdo {
    /// PDO index (0x1600.. outputs, 0x1A00.. inputs).
    pub index: u16,
    /// The SyncManager it is assigned to.
    pub sync_manager: u8,
    /// Its entries.
    pub entries: Vec<PdoEntry>,
}

/// An SII image (little-endian bytes, even length).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SiiImage {
    bytes: Vec<u8>,
}

/// A category of an image: type and data bytes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Category<'a> {
    /// Category type.
    pub kind: u16,
    /// Data bytes (length word × 2, clipped to the image).
    pub data: &'a [u8],
}

impl SiiImage {
    /// Loads a raw EEPROM dump (as ethercrab's `dump-eeprom` or SOEM write them).
    ///
    /// # Errors
    /// [`SiiError::BadLength`] if the dump is shorter than the header or odd.
    pub fn from_bytes(bytes: &[u8]) -> Result<Self, SiiError> {
        if bytes.len() < 2 * FIRST_CATEGORY_WORD || !bytes.len().is_multiple_of(2) {
            return Err(SiiError::BadLength { len: bytes.len() });
        }
        Ok(SiiImage {
            bytes: bytes.to_vec(),
        })
    }

    /// Loads a raw EEPROM dump file.
    ///
    /// # Errors
    /// [`SiiError::Io`] if it cannot be read, else as [`SiiImage::from_bytes`].
    pub fn from_file(path: &Path) -> Result<Self, SiiError> {
        let bytes = std::fs::read(path).map_err(|source| SiiError::Io {
            path: path.display().to_string(),
            source,
        })?;
        SiiImage::from_bytes(&bytes)
    }

    /// The image bytes.
    #[must_use]
    pub fn as_bytes(&self) -> &[u8] {
        &self.bytes
    }

    /// Word `i`, or 0xFFFF (erased EEPROM) past the end.
    #[must_use]
    pub fn word(&self, i: usize) -> u16 {
        match self.bytes.get(2 * i..2 * i + 2) {
            Some(b) => u16::from_le_bytes([b[0], b[1]]),
            None => 0xFFFF,
        }
    }

    fn dword(&self, i: usize) -> u32 {
        u32::from(self.word(i)) | (u32::from(self.word(i + 1)) << 16)
    }

    /// Copies the bytes from word address `word` into `out`; past the end reads 0xFF.
    pub fn read_into(&self, word: usize, out: &mut [u8]) {
        for (k, o) in out.iter_mut().enumerate() {
            *o = word
                .checked_mul(2)
                .and_then(|b| b.checked_add(k))
                .and_then(|b| self.bytes.get(b))
                .copied()
                .unwrap_or(0xFF);
        }
    }

    /// The station alias (word 4).
    #[must_use]
    pub fn alias(&self) -> u16 {
        self.word(4)
    }

    /// The identity (words 8..15).
    #[must_use]
    pub fn identity(&self) -> Identity {
        Identity {
            vendor: self.dword(8),
            product: self.dword(10),
            revision: self.dword(12),
            serial: self.dword(14),
        }
    }

    /// The standard mailbox (words 0x18..0x1C).
    #[must_use]
    pub fn mailbox(&self) -> MailboxConfig {
        MailboxConfig {
            receive_offset: self.word(0x18),
            receive_size: self.word(0x19),
            send_offset: self.word(0x1A),
            send_size: self.word(0x1B),
            protocols: self.word(0x1C),
        }
    }

    /// The categories in image order, stopping at End, at the end of the image, or
    /// after 32 empty categories (as ethercrab's walk does).
    pub fn categories(&self) -> impl Iterator<Item = Category<'_>> + '_ {
        let mut at = FIRST_CATEGORY_WORD;
        let mut empty = 0;
        std::iter::from_fn(move || {
            loop {
                let kind = self.word(at);
                if kind == CAT_END || 2 * at + 4 > self.bytes.len() || empty >= 32 {
                    return None;
                }
                let words = usize::from(self.word(at + 1));
                let start = 2 * (at + 2);
                let end = (start + 2 * words).min(self.bytes.len());
                at += 2 + words;
                if words == 0 {
                    empty += 1;
                    continue;
                }
                return Some(Category {
                    kind,
                    data: &self.bytes[start.min(end)..end],
                });
            }
        })
    }

    /// The first category of a type.
    #[must_use]
    pub fn category(&self, kind: u16) -> Option<&[u8]> {
        self.categories().find(|c| c.kind == kind).map(|c| c.data)
    }

    /// The SyncManager category entries.
    #[must_use]
    pub fn sync_managers(&self) -> Vec<SiiSyncManager> {
        self.category(CAT_SYNC_MANAGER)
            .unwrap_or(&[])
            .chunks_exact(8)
            .map(|c| SiiSyncManager {
                start: u16::from_le_bytes([c[0], c[1]]),
                len: u16::from_le_bytes([c[2], c[3]]),
                control: c[4],
                enable: c[6],
                kind: c[7],
            })
            .collect()
    }

    /// The PDOs of a TxPDO ([`CAT_TXPDO`]) or RxPDO ([`CAT_RXPDO`]) category; a truncated
    /// PDO at the end is dropped.
    #[must_use]
    pub fn pdos(&self, kind: u16) -> Vec<Pdo> {
        let mut data = self.category(kind).unwrap_or(&[]);
        let mut out = Vec::new();
        while data.len() >= 8 {
            let n = usize::from(data[2]);
            let Some(entries) = data.get(8..8 + 8 * n) else {
                break;
            };
            out.push(Pdo {
                index: u16::from_le_bytes([data[0], data[1]]),
                sync_manager: data[3],
                entries: entries
                    .chunks_exact(8)
                    .map(|e| PdoEntry {
                        index: u16::from_le_bytes([e[0], e[1]]),
                        subindex: e[2],
                        data_type: e[4],
                        bits: e[5],
                    })
                    .collect(),
            });
            data = &data[8 + 8 * n..];
        }
        out
    }

    /// Process-data bytes on SyncManager `sm` from the PDOs of `kind`: ⌈Σ bits / 8⌉,
    /// the size ethercrab gives the SM in the SII (no CoE) path.
    #[must_use]
    pub fn pdo_bytes(&self, kind: u16, sm: u8) -> u16 {
        let bits: u32 = self
            .pdos(kind)
            .iter()
            .filter(|p| p.sync_manager == sm)
            .flat_map(|p| p.entries.iter())
            .map(|e| u32::from(e.bits))
            .sum();
        bits.div_ceil(8).min(u32::from(u16::MAX)) as u16
    }

    /// The strings of the Strings category (index 1 is the first).
    #[must_use]
    pub fn strings(&self) -> Vec<String> {
        let data = self.category(CAT_STRINGS).unwrap_or(&[]);
        let Some((&count, mut rest)) = data.split_first() else {
            return Vec::new();
        };
        let mut out = Vec::new();
        for _ in 0..count {
            let Some((&len, tail)) = rest.split_first() else {
                break;
            };
            let len = usize::from(len).min(tail.len());
            out.push(String::from_utf8_lossy(&tail[..len]).into_owned());
            rest = &tail[len..];
        }
        out
    }
}

/// Builds an SII image from its parts.
///
/// ```
/// use semdyn::sim::esc::sii::{Identity, SiiBuilder, CAT_GENERAL};
/// let image = SiiBuilder::new(Identity { vendor: 1, product: 2, revision: 3, serial: 4 })
///     .strings(&["TMCM-1610"])
///     .general(1, 1)
///     .build()?;
/// assert_eq!(image.identity().product, 2);
/// assert_eq!(image.strings(), vec!["TMCM-1610".to_string()]);
/// assert!(image.category(CAT_GENERAL).is_some());
/// # Ok::<(), semdyn::sim::esc::sii::SiiError>(())
/// ```
#[derive(Debug, Clone, Default)]
pub struct SiiBuilder {
    identity: Identity,
    alias: u16,
    mailbox: MailboxConfig,
    strings: Vec<String>,
    general: Option<(u8, u8)>,
    fmmus: Vec<u8>,
    sync_managers: Vec<SiiSyncManager>,
    tx_pdos: Vec<Pdo>,
    rx_pdos: Vec<Pdo>,
}

impl SiiBuilder {
    /// An image with this identity and nothing else.
    #[must_use]
    pub fn new(identity: Identity) -> Self {
        SiiBuilder {
            identity,
            ..SiiBuilder::default()
        }
    }

    /// The station alias (word 4).
    #[must_use]
    pub fn alias(mut self, alias: u16) -> Self {
        self.alias = alias;
        self
    }

    /// The standard mailbox words.
    #[must_use]
    pub fn mailbox(mut self, mailbox: MailboxConfig) -> Self {
        self.mailbox = mailbox;
        self
    }

    /// The Strings category.
    #[must_use]
    pub fn strings(mut self, strings: &[&str]) -> Self {
        self.strings = strings.iter().map(|s| (*s).to_string()).collect();
        self
    }

    /// A General category of 16 words with OrderIdx and NameIdx (1-based string
    /// indices) and every flag 0.
    #[must_use]
    pub fn general(mut self, order_index: u8, name_index: u8) -> Self {
        self.general = Some((order_index, name_index));
        self
    }

    /// The FMMU category: one usage byte per FMMU (1 outputs, 2 inputs, 3 SM status,
    /// 0xFF unused).
    #[must_use]
    pub fn fmmus(mut self, usages: &[u8]) -> Self {
        self.fmmus = usages.to_vec();
        self
    }

    /// Appends a SyncManager category entry.
    #[must_use]
    pub fn sync_manager(mut self, sm: SiiSyncManager) -> Self {
        self.sync_managers.push(sm);
        self
    }

    /// Appends a TxPDO (inputs).
    #[must_use]
    pub fn tx_pdo(mut self, pdo: Pdo) -> Self {
        self.tx_pdos.push(pdo);
        self
    }

    /// Appends an RxPDO (outputs).
    #[must_use]
    pub fn rx_pdo(mut self, pdo: Pdo) -> Self {
        self.rx_pdos.push(pdo);
        self
    }

    /// The image.
    ///
    /// # Errors
    /// A [`SiiError`] if a string or category does not fit its length field.
    pub fn build(&self) -> Result<SiiImage, SiiError> {
        let mut w = [0u16; FIRST_CATEGORY_WORD];
        w[4] = self.alias;
        let id = self.identity;
        for (k, v) in [id.vendor, id.product, id.revision, id.serial]
            .into_iter()
            .enumerate()
        {
            w[8 + 2 * k] = v as u16;
            w[9 + 2 * k] = (v >> 16) as u16;
        }
        let m = self.mailbox;
        w[0x18] = m.receive_offset;
        w[0x19] = m.receive_size;
        w[0x1A] = m.send_offset;
        w[0x1B] = m.send_size;
        w[0x1C] = m.protocols;
        // 16 kbit EEPROM (value = kbit − 1), SII version 1, as in docs/ethercat.md §"Minimal SII image".
        w[0x3E] = 15;
        w[0x3F] = 1;
        w[7] = checksum(&w[..7]);
        let mut bytes: Vec<u8> = w.iter().flat_map(|x| x.to_le_bytes()).collect();

        if !self.strings.is_empty() {
            if self.strings.len() > 255 {
                return Err(SiiError::TooManyStrings {
                    count: self.strings.len(),
                });
            }
            let mut data = vec![self.strings.len() as u8];
            for (i, s) in self.strings.iter().enumerate() {
                let len = u8::try_from(s.len()).map_err(|_| SiiError::StringTooLong {
                    index: i + 1,
                    len: s.len(),
                })?;
                data.push(len);
                data.extend_from_slice(s.as_bytes());
            }
            push_category(&mut bytes, CAT_STRINGS, data)?;
        }
        if let Some((order, name)) = self.general {
            let mut data = vec![0u8; 32];
            data[2] = order;
            data[3] = name;
            push_category(&mut bytes, CAT_GENERAL, data)?;
        }
        if !self.fmmus.is_empty() {
            push_category(&mut bytes, CAT_FMMU, self.fmmus.clone())?;
        }
        if !self.sync_managers.is_empty() {
            let mut data = Vec::new();
            for sm in &self.sync_managers {
                data.extend_from_slice(&sm.start.to_le_bytes());
                data.extend_from_slice(&sm.len.to_le_bytes());
                data.extend_from_slice(&[sm.control, 0, sm.enable, sm.kind]);
            }
            push_category(&mut bytes, CAT_SYNC_MANAGER, data)?;
        }
        for (kind, pdos) in [(CAT_TXPDO, &self.tx_pdos), (CAT_RXPDO, &self.rx_pdos)] {
            if pdos.is_empty() {
                continue;
            }
            let mut data = Vec::new();
            for p in pdos {
                data.extend_from_slice(&p.index.to_le_bytes());
                data.extend_from_slice(&[p.entries.len() as u8, p.sync_manager, 0, 0, 0, 0]);
                for e in &p.entries {
                    data.extend_from_slice(&e.index.to_le_bytes());
                    data.extend_from_slice(&[e.subindex, 0, e.data_type, e.bits, 0, 0]);
                }
            }
            push_category(&mut bytes, kind, data)?;
        }
        bytes.extend_from_slice(&CAT_END.to_le_bytes());
        Ok(SiiImage { bytes })
    }
}

/// Appends a category, padding its data to whole words.
fn push_category(bytes: &mut Vec<u8>, kind: u16, mut data: Vec<u8>) -> Result<(), SiiError> {
    if !data.len().is_multiple_of(2) {
        data.push(0);
    }
    let words = data.len() / 2;
    let len = u16::try_from(words).map_err(|_| SiiError::CategoryTooLong { kind, words })?;
    bytes.extend_from_slice(&kind.to_le_bytes());
    bytes.extend_from_slice(&len.to_le_bytes());
    bytes.extend_from_slice(&data);
    Ok(())
}

/// The SII header checksum (word 7): CRC-8, polynomial 0x07, initial 0xFF, over the
/// bytes of words 0..6. Masters do not verify it (ethercrab does not); real images carry it.
fn checksum(words: &[u16]) -> u16 {
    let mut crc: u8 = 0xFF;
    for b in words.iter().flat_map(|w| w.to_le_bytes()) {
        crc ^= b;
        for _ in 0..8 {
            crc = if crc & 0x80 != 0 {
                (crc << 1) ^ 0x07
            } else {
                crc << 1
            };
        }
    }
    u16::from(crc)
}

/// Authored SII images for the youBot arm.
///
/// **Assumptions** (no real dump is available, docs/ethercat.md §"youBot joint modules on the bus"): the names are the
/// ones the drivers match ("KR-843", "TMCM-1610"); the vendor ID, product codes and
/// revisions are placeholders chosen here, not the modules' values; the power board
/// has no mailbox and no process data; the joint declares a 32/32-byte mailbox
/// without CoE (protocols 0) and the SII PDOs of docs/youbot.md §"Process data". Replace with
/// [`SiiImage::from_file`] on a dump of a real module.
pub mod youbot {
    use super::*;

    /// Placeholder vendor ID ("YB" in the high half): **an assumption**, the real one
    /// is not public ([`ArmIdentity::emulated`](crate::bus::ArmIdentity::emulated)).
    pub const ASSUMED_VENDOR_ID: u32 = crate::bus::device::EMULATED_VENDOR;
    /// Placeholder product code of the arm power board (its model number, 843):
    /// **an assumption**.
    pub const ASSUMED_POWER_BOARD_PRODUCT: u32 = crate::bus::device::EMULATED_POWER_BOARD_PRODUCT;
    /// Placeholder product code of a joint module (its model number, 1610): **an
    /// assumption**.
    pub const ASSUMED_JOINT_PRODUCT: u32 = crate::bus::device::EMULATED_JOINT_PRODUCT;
    /// The name of the arm power board (docs/youbot.md §"EtherCAT devices and timing").
    pub const POWER_BOARD_NAME: &str = "KR-843";
    /// The name of the newer arm joint module (docs/youbot.md §"EtherCAT devices and timing").
    pub const JOINT_NAME: &str = "TMCM-1610";
    /// Receive mailbox (SM0) of a joint (docs/ethercat.md §"Minimal SII image").
    pub const JOINT_MAILBOX_OUT: u16 = 0x1000;
    /// Send mailbox (SM1) of a joint.
    pub const JOINT_MAILBOX_IN: u16 = 0x1080;
    /// Mailbox size of a joint (both directions; TMCL frames use the first 8 bytes).
    pub const JOINT_MAILBOX_SIZE: u16 = 32;
    /// Output SM (SM2) start of a joint.
    pub const JOINT_OUTPUTS: u16 = 0x1100;
    /// Input SM (SM3) start of a joint.
    pub const JOINT_INPUTS: u16 = 0x1180;
    /// Output bytes of a joint: i32 value + u8 controller mode (docs/youbot.md §"Process data").
    pub const JOINT_OUTPUT_BYTES: u16 = 5;

    /// The joint firmware generations (one concept with the bus's and the PDO
    /// decoder's).
    pub use crate::youbot::pdo::JointFirmware;

    /// The placeholder SII revision number of a joint module running `firmware`
    /// (148 / 200): **an assumption**, no public source gives the real one.
    #[must_use]
    pub fn assumed_revision(firmware: JointFirmware) -> u32 {
        match firmware {
            JointFirmware::V1_48 => 148,
            JointFirmware::V2_00 => 200,
        }
    }

    /// The arm power board: Strings and General only, no mailbox, no SM, no PDO.
    ///
    /// # Errors
    /// None in practice (the authored parts fit); the builder's error is passed on.
    pub fn power_board(serial: u32) -> Result<SiiImage, SiiError> {
        SiiBuilder::new(Identity {
            vendor: ASSUMED_VENDOR_ID,
            product: ASSUMED_POWER_BOARD_PRODUCT,
            revision: 1,
            serial,
        })
        .strings(&[POWER_BOARD_NAME])
        .general(1, 1)
        .build()
    }

    /// A joint module ("TMCM-1610") with the given firmware's input size: the image of
    /// docs/ethercat.md §"Minimal SII image" (FMMU [1, 2, 3, FF], SM0..SM3, TxPDO 0x1A00 on SM3 of 32-bit
    /// entries, RxPDO 0x1600 on SM2 of 32 + 8 bits).
    ///
    /// ```
    /// use semdyn::sim::esc::sii::{CAT_RXPDO, CAT_TXPDO, youbot};
    /// let image = youbot::joint(youbot::JointFirmware::V1_48, 1)?;
    /// assert_eq!(image.pdo_bytes(CAT_RXPDO, 2), 5);
    /// assert_eq!(image.pdo_bytes(CAT_TXPDO, 3), 20);
    /// # Ok::<(), semdyn::sim::esc::sii::SiiError>(())
    /// ```
    ///
    /// # Errors
    /// None in practice; the builder's error is passed on.
    pub fn joint(firmware: JointFirmware, serial: u32) -> Result<SiiImage, SiiError> {
        let inputs = u16::try_from(firmware.input_len()).unwrap_or(u16::MAX);
        // Object indices 0x6000 (inputs) / 0x7000 (outputs) are an assumption: the
        // SII path only sums the bit lengths.
        let tx_entries = (0..inputs / 4)
            .map(|k| PdoEntry {
                index: 0x6000,
                subindex: k as u8 + 1,
                data_type: 0x04,
                bits: 32,
            })
            .collect();
        SiiBuilder::new(Identity {
            vendor: ASSUMED_VENDOR_ID,
            product: ASSUMED_JOINT_PRODUCT,
            revision: assumed_revision(firmware),
            serial,
        })
        .mailbox(MailboxConfig {
            receive_offset: JOINT_MAILBOX_OUT,
            receive_size: JOINT_MAILBOX_SIZE,
            send_offset: JOINT_MAILBOX_IN,
            send_size: JOINT_MAILBOX_SIZE,
            protocols: 0,
        })
        .strings(&[JOINT_NAME])
        .general(1, 1)
        .fmmus(&[0x01, 0x02, 0x03, 0xFF])
        .sync_manager(SiiSyncManager {
            start: JOINT_MAILBOX_OUT,
            len: JOINT_MAILBOX_SIZE,
            control: 0x26,
            enable: 1,
            kind: 1,
        })
        .sync_manager(SiiSyncManager {
            start: JOINT_MAILBOX_IN,
            len: JOINT_MAILBOX_SIZE,
            control: 0x22,
            enable: 1,
            kind: 2,
        })
        .sync_manager(SiiSyncManager {
            start: JOINT_OUTPUTS,
            len: JOINT_OUTPUT_BYTES,
            control: 0x64,
            enable: 1,
            kind: 3,
        })
        .sync_manager(SiiSyncManager {
            start: JOINT_INPUTS,
            len: inputs,
            control: 0x20,
            enable: 1,
            kind: 4,
        })
        .tx_pdo(Pdo {
            index: 0x1A00,
            sync_manager: 3,
            entries: tx_entries,
        })
        .rx_pdo(Pdo {
            index: 0x1600,
            sync_manager: 2,
            entries: vec![
                PdoEntry {
                    index: 0x7000,
                    subindex: 1,
                    data_type: 0x04,
                    bits: 32,
                },
                PdoEntry {
                    index: 0x7000,
                    subindex: 2,
                    data_type: 0x05,
                    bits: 8,
                },
            ],
        })
        .build()
    }
}

#[cfg(test)]
mod tests {
    use super::youbot::*;
    use super::*;

    #[test]
    fn joint_image_has_the_documented_words_and_categories() {
        let img = joint(JointFirmware::V2_00, 7).unwrap();
        assert_eq!(img.word(0x3E), 15);
        assert_eq!(img.word(0x3F), 1);
        assert_eq!(img.identity().serial, 7);
        assert_eq!(img.identity().revision, 200);
        assert_eq!(img.mailbox().receive_size, 32);
        assert_eq!(img.pdo_bytes(CAT_TXPDO, 3), 32);
        let kinds: Vec<u16> = img.categories().map(|c| c.kind).collect();
        assert_eq!(kinds, vec![10, 30, 40, 41, 50, 51]);
        assert_eq!(img.category(CAT_FMMU), Some(&[1u8, 2, 3, 0xFF][..]));
        let sms = img.sync_managers();
        assert_eq!(sms.len(), 4);
        assert_eq!(
            (sms[2].start, sms[2].len, sms[2].control, sms[2].kind),
            (0x1100, 5, 0x64, 3)
        );
    }

    #[test]
    fn power_board_has_strings_and_general_only() {
        let img = power_board(0).unwrap();
        let kinds: Vec<u16> = img.categories().map(|c| c.kind).collect();
        assert_eq!(kinds, vec![10, 30]);
        assert!(!img.mailbox().present());
        assert_eq!(img.strings(), vec!["KR-843".to_string()]);
    }

    #[test]
    fn raw_dumps_round_trip_and_bad_lengths_are_refused() {
        let img = joint(JointFirmware::V1_48, 1).unwrap();
        assert_eq!(SiiImage::from_bytes(img.as_bytes()).unwrap(), img);
        assert!(matches!(
            SiiImage::from_bytes(&[0; 127]),
            Err(SiiError::BadLength { len: 127 })
        ));
        let mut out = [0u8; 4];
        img.read_into(1_000_000, &mut out);
        assert_eq!(out, [0xFF; 4]);
    }
}
