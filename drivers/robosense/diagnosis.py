"""The DIFOP's fault-diagnosis block (RS32 and RS80): board temperatures, the motor's real speed,
the GPS time lock.

Where it is: rs_driver's `RS32DifopPkt`/`RS80DifopPkt` (decoder_RS32.hpp, decoder_RS80.hpp) put
`RSDiagnoV1 diagno` (40 bytes) just before `gprmc[86]` and the vertical angle table at 468, so
the block is bytes 342-381 of both models. Its fields, from `RSDiagnoV1` and the RS-LiDAR-32
user manual, Appendix B.11 "Fault Diagnosis" (1-based byte numbers of the block):

| bytes | field |
|---|---|
| 1-9 | reserved |
| 10-11 | cksum_st: temperature compensation, 0 working, 1 abnormal |
| 12-15 | manc_err1, manc_err2 (bit error counters) |
| 16 | gps_st: bit0 PPS lock, bit1 GPRMC lock, bit2 UTC lock |
| 17-24 | temperature1..4: 1 and 2 the bottom board, 3 and 4 the top board |
| 25-26 | temperature5 (bottom board, another sensor) |
| 32-33 | real motor speed: (256 * r_rpm1 + r_rpm2) / 6 rpm |

A temperature register (big-endian, as every DIFOP field): bit 15 the sign, bits 14-3 the value,
bits 2-0 invalid. The manual prints the scale as an image; the register is the one the RS32 MSOP
header carries in bytes 38-39 (same bit layout, little-endian there), which rs_driver
(`parseTempInLe`, basic_attr.hpp) reads as sign-and-magnitude at 0.0625 °C a step, so that scale
is used here. temperature5 has another layout (bits 11-0, no stated scale): not decoded.
"""

from __future__ import annotations

from dataclasses import dataclass

DIAGNOSIS_OFFSET = 342
DIAGNOSIS_LEN = 40
_CKSUM = DIAGNOSIS_OFFSET + 9
_GPS = DIAGNOSIS_OFFSET + 15
_TEMPS = DIAGNOSIS_OFFSET + 16  # temperature1..4, two bytes each
_RPM = DIAGNOSIS_OFFSET + 31
STEP_C = 0.0625
TEMP_MAX_STEPS = (1 << 12) - 1


@dataclass(frozen=True)
class Diagnosis:
    """What a DIFOP says of the unit's state. Board temperatures in °C (two sensors a board)."""

    bottom_c: tuple[float, float]
    top_c: tuple[float, float]
    motor_rpm: float
    pps_lock: bool
    gprmc_lock: bool
    utc_lock: bool
    compensation_ok: bool

    @property
    def bottom_board_c(self) -> float:
        return (self.bottom_c[0] + self.bottom_c[1]) / 2

    @property
    def top_board_c(self) -> float:
        return (self.top_c[0] + self.top_c[1]) / 2


def register_c(raw: int) -> float:
    """One temperature register (16 bits) in °C."""
    value = (raw >> 3) & TEMP_MAX_STEPS
    return (-value if raw & 0x8000 else value) * STEP_C


def encode_register(celsius: float) -> int:
    """The register a unit writes for `celsius` (nearest step; invalid bits 0)."""
    steps = round(abs(celsius) / STEP_C)
    if steps > TEMP_MAX_STEPS:
        raise ValueError(f"{celsius} °C does not fit a DIFOP temperature register")
    return (0x8000 if celsius < 0 and steps else 0) | steps << 3


def decode_diagnosis(data: bytes) -> Diagnosis:
    """The diagnosis block of a whole (length- and magic-checked) DIFOP payload."""
    temps = [register_c(int.from_bytes(data[_TEMPS + 2 * i : _TEMPS + 2 * i + 2], "big"))
             for i in range(4)]
    gps = data[_GPS]
    return Diagnosis(
        bottom_c=(temps[0], temps[1]),
        top_c=(temps[2], temps[3]),
        motor_rpm=(256 * data[_RPM] + data[_RPM + 1]) / 6,
        pps_lock=bool(gps & 0x01),
        gprmc_lock=bool(gps & 0x02),
        utc_lock=bool(gps & 0x04),
        compensation_ok=int.from_bytes(data[_CKSUM : _CKSUM + 2], "big") == 0,
    )


def encode_diagnosis(pkt: bytearray, diag: Diagnosis) -> None:
    """Write `diag` into a DIFOP being built (the fake unit's side)."""
    for i, celsius in enumerate((*diag.bottom_c, *diag.top_c)):
        pkt[_TEMPS + 2 * i : _TEMPS + 2 * i + 2] = encode_register(celsius).to_bytes(2, "big")
    speed = round(diag.motor_rpm * 6)
    pkt[_RPM : _RPM + 2] = speed.to_bytes(2, "big")
    pkt[_GPS] = diag.pps_lock | diag.gprmc_lock << 1 | diag.utc_lock << 2
    pkt[_CKSUM : _CKSUM + 2] = (0 if diag.compensation_ok else 1).to_bytes(2, "big")
