#include "hal/stm32f407/nrf24.hpp"

#include "hal/stm32f407/board.hpp"

namespace fw {

namespace {
using namespace fw::reg;
// nRF24L01+ product specification v1.0, section 8.3 (commands) and 9 (registers).
constexpr std::uint8_t R_REGISTER = 0x00, W_REGISTER = 0x20, R_RX_PAYLOAD = 0x61,
                       W_TX_PAYLOAD = 0xA0, FLUSH_TX = 0xE1, FLUSH_RX = 0xE2, NOP = 0xFF;
constexpr std::uint8_t CONFIG = 0x00, EN_AA = 0x01, EN_RXADDR = 0x02, SETUP_AW = 0x03,
                       SETUP_RETR = 0x04, RF_CH = 0x05, RF_SETUP = 0x06, STATUS = 0x07,
                       RX_ADDR_P0 = 0x0A, TX_ADDR = 0x10, RX_PW_P0 = 0x11, FIFO_STATUS = 0x17;
constexpr std::uint8_t CONFIG_PRIM_RX = 1u << 0, CONFIG_PWR_UP = 1u << 1, CONFIG_CRCO = 1u << 2,
                       CONFIG_EN_CRC = 1u << 3;
constexpr std::uint8_t STATUS_RX_DR = 1u << 6, STATUS_TX_DS = 1u << 5, STATUS_MAX_RT = 1u << 4;
constexpr std::uint8_t FIFO_RX_EMPTY = 1u << 0;
constexpr std::uint8_t kPayload = 32;

void csn(bool high) { pin_write(board::kRadioCsn.port, board::kRadioCsn.pin, high); }
void ce(bool high) { pin_write(board::kRadioCe.port, board::kRadioCe.pin, high); }
void spin(std::uint32_t n) {
  for (volatile std::uint32_t i = 0; i < n; i = i + 1) {
  }
}
}  // namespace

std::uint8_t Nrf24::xfer(std::uint8_t b) {
  // Bounded waits: a missing chip must not hang the control loop.
  for (int i = 0; i < 1000 && !(at(SPI1 + SPI_SR) & SPI_SR_TXE); ++i) {
  }
  at(SPI1 + SPI_DR) = b;
  for (int i = 0; i < 1000 && !(at(SPI1 + SPI_SR) & SPI_SR_RXNE); ++i) {
  }
  return static_cast<std::uint8_t>(at(SPI1 + SPI_DR));
}

std::uint8_t Nrf24::command(std::uint8_t cmd, const std::uint8_t* tx, std::uint8_t* rx, std::size_t n) {
  csn(false);
  const std::uint8_t status = xfer(cmd);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t r = xfer(tx ? tx[i] : NOP);
    if (rx) rx[i] = r;
  }
  csn(true);
  return status;
}

void Nrf24::write_reg(std::uint8_t r, std::uint8_t v) { command(static_cast<std::uint8_t>(W_REGISTER | r), &v, nullptr, 1); }

std::uint8_t Nrf24::read_reg(std::uint8_t r) {
  std::uint8_t v = 0;
  command(static_cast<std::uint8_t>(R_REGISTER | r), nullptr, &v, 1);
  return v;
}

bool Nrf24::init(std::uint8_t rf_channel) {
  at(RCC_APB2ENR) |= 1u << 12;  // SPI1
  pin_mode(GPIOA, 5, PinMode::Alt, 5);
  pin_mode(GPIOA, 6, PinMode::Alt, 5);
  pin_mode(GPIOA, 7, PinMode::Alt, 5);
  pin_mode(board::kRadioCsn.port, board::kRadioCsn.pin, PinMode::Output);
  pin_mode(board::kRadioCe.port, board::kRadioCe.pin, PinMode::Output);
  csn(true);
  ce(false);
  // Master, mode 0, 84 MHz / 16 = 5.25 MHz (chip max 10 MHz), software NSS.
  at(SPI1 + SPI_CR1) = SPI_CR1_MSTR | (3u << 3) | SPI_CR1_SSM | SPI_CR1_SSI;
  at(SPI1 + SPI_CR1) |= SPI_CR1_SPE;

  write_reg(SETUP_AW, 0x03);  // 5-byte addresses
  if (read_reg(SETUP_AW) != 0x03) return present_ = false;
  write_reg(EN_AA, 0x00);
  write_reg(SETUP_RETR, 0x00);
  write_reg(EN_RXADDR, 0x01);
  write_reg(RF_SETUP, 0x0E);  // 2 Mbit/s (RF_DR_HIGH), 0 dBm
  write_reg(RX_PW_P0, kPayload);
  command(static_cast<std::uint8_t>(W_REGISTER | RX_ADDR_P0), kCommandAddr, nullptr, 5);
  command(static_cast<std::uint8_t>(W_REGISTER | TX_ADDR), kFeedbackAddr, nullptr, 5);
  set_channel(rf_channel);
  command(FLUSH_RX, nullptr, nullptr, 0);
  command(FLUSH_TX, nullptr, nullptr, 0);
  write_reg(STATUS, STATUS_RX_DR | STATUS_TX_DS | STATUS_MAX_RT);
  enter_rx();
  return present_ = true;
}

void Nrf24::set_channel(std::uint8_t ch) { write_reg(RF_CH, ch > 125 ? 125 : ch); }

void Nrf24::enter_rx() {
  ce(false);
  write_reg(CONFIG, CONFIG_EN_CRC | CONFIG_CRCO | CONFIG_PWR_UP | CONFIG_PRIM_RX);
  ce(true);  // RX settling takes 130 us; packets before that are simply missed
  tx_busy_ = false;
}

std::size_t Nrf24::receive(std::uint8_t* buf, std::size_t cap) {
  if (!present_ || tx_busy_ || cap < kPayload) return 0;
  if (read_reg(FIFO_STATUS) & FIFO_RX_EMPTY) return 0;
  command(R_RX_PAYLOAD, nullptr, buf, kPayload);
  write_reg(STATUS, STATUS_RX_DR);
  return kPayload;
}

void Nrf24::send(const std::uint8_t* data, std::size_t len) {
  if (!present_ || len > kPayload) return;
  ce(false);
  write_reg(CONFIG, CONFIG_EN_CRC | CONFIG_CRCO | CONFIG_PWR_UP);  // PTX
  command(FLUSH_TX, nullptr, nullptr, 0);
  command(W_TX_PAYLOAD, data, nullptr, len);
  ce(true);
  spin(400);  // CE high >= 10 us starts the transmission (~2.4k cycles at 168 MHz)
  ce(false);
  tx_busy_ = true;
  tx_polls_ = 0;
}

void Nrf24::poll() {
  if (!tx_busy_) return;
  const std::uint8_t st = command(NOP, nullptr, nullptr, 0);
  // 18 bytes at 2 Mbit/s + 130 us settling is ~0.25 ms; give up after ~5 ms of polls.
  if ((st & (STATUS_TX_DS | STATUS_MAX_RT)) || ++tx_polls_ > 5000) {
    write_reg(STATUS, STATUS_TX_DS | STATUS_MAX_RT);
    enter_rx();
  }
}

}  // namespace fw
