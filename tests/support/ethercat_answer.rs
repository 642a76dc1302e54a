// A stand-in for EtherCAT devices, shared by the bus tests (`#[path]`-included): it
// answers a frame's first datagram as `devices` devices that each OR'd `byte` into
// its data would (data = byte, WKC = devices), with the source MAC's U/L bit set as
// an ESC does. The real emulator is `semdyn::sim`; this only exercises the wire.

/// Where a frame's first datagram's data starts: Ethernet (14), EtherCAT header (2),
/// datagram header (10).
const DATA: usize = 26;

/// The reply to `frame`.
pub fn answer(frame: &[u8], devices: u16, byte: u8) -> Vec<u8> {
    let mut r = frame.to_vec();
    r[6] |= 0x02;
    let len = usize::from(u16::from_le_bytes([r[DATA - 4], r[DATA - 3]]) & 0x07ff);
    r[DATA..DATA + len].fill(byte);
    r[DATA + len..DATA + len + 2].copy_from_slice(&devices.to_le_bytes());
    r
}
